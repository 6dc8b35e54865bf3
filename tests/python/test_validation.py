"""The validation report's measures (tools/report/validation.py) on inputs with
known answers, and its handling of scenes that were not run."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("validation", ROOT / "tools" / "report" / "validation.py")
validation = importlib.util.module_from_spec(spec)
spec.loader.exec_module(validation)


def test_tail_share_separates_gaussian_from_exponential():
    rng = np.random.default_rng(3)
    # beyond mean + 2 sd: 1 - Phi(2) = 2.28% for a Gaussian, exp(-3) = 4.98% for an exponential
    assert validation.tail_excess(rng.normal(100.0, 15.0, 200000)) == pytest.approx(0.0228, abs=0.002)
    assert validation.tail_excess(rng.exponential(40.0, 200000)) == pytest.approx(np.exp(-3.0), abs=0.002)


def test_components_of_the_contact_graph():
    # cells 1-2-3 touch in a chain, 4-5 touch, 6 is alone; 7 is not among the ids
    a, b = np.array([1, 2, 4, 3, 6]), np.array([2, 3, 5, 7, 7])
    assert validation.components([1, 2, 3, 4, 5, 6], a, b).tolist() == [3, 2, 1]
    # counting only 1, 4, 5, 6: 3 and 2 join the chain but do not count
    assert validation.components([1, 2, 3, 4, 5, 6], a, b, count=[1, 4, 5, 6]).tolist() == [2, 1, 1]
    # 1 and 4 touch only through 2 (say, a dead cell): one component when 2 is in ids
    a, b = np.array([1, 2]), np.array([2, 4])
    assert validation.components([1, 4], a, b).tolist() == [1, 1]
    assert validation.components([1, 2, 4], a, b, count=[1, 4]).tolist() == [2]


def test_area_peaks_and_boundary_cells():
    run = {"area": np.array([92.0, 94.0, 96.0, 60.0, 20.0, 22.0]), "alive": np.array([1, 1, 1, 1, 0, 0])}
    peak, collapsed, median = validation.area_peaks(run)
    assert peak == 90.0 and collapsed == 2 and median == pytest.approx(21.0)
    # stiff 1, 2 and 5 (dead); soft 3, 4; 1-3, 2-4, 3-4 and 5-3 touch; 6 is a stiff cell alone
    run = {"id": np.array([1, 2, 3, 4, 5, 6]), "type": np.array([1, 1, 2, 2, 1, 1]),
           "alive": np.array([1, 1, 1, 1, 0, 1]),
           "a": np.array([1, 2, 3, 3]), "b": np.array([3, 4, 4, 5]),
           "ta": np.array([1, 1, 2, 2]), "tb": np.array([2, 2, 2, 1])}
    at, away = validation.boundary_cells(run, 1, 2)
    assert at.tolist() == [True, True, False, False, False, False]
    assert away.tolist() == [False, False, False, False, False, True]
    at, away = validation.boundary_cells(run, 2, 1)
    assert at.tolist() == [False, False, True, True, False, False] and not away.any()


def test_a_count_is_clearly_larger_only_beyond_its_noise():
    assert not validation.clearly_more(17, 16) and not validation.clearly_more(135, 129)
    assert validation.clearly_more(40, 20) and not validation.clearly_more(20, 40)


def test_friction_reason_says_what_the_numbers_show():
    within = validation.friction_reason(135, 127, 0.237, 0.225)
    assert "difference, 8, is within the counting noise" in within and "sqrt(262) = 16" in within
    assert "not the less porous one (0.237 against 0.225)" in within
    assert "goes the paper's way (0.200 against 0.250)" in validation.friction_reason(135, 127, 0.2, 0.25)
    fewer = validation.friction_reason(120, 127, 0.2, 0.25)
    assert fewer.startswith("No more living cells at mu = 0 (120 against 127)")
    assert "counting noise" not in validation.friction_reason(200, 100, 0.3, 0.25)


def test_a_report_row_may_bring_its_own_reason(tmp_path):
    rows = [("Friction: claim", "measured", "partly", None, "computed reason"),
            ("Death: claim", "measured", "reproduced", None)]
    out = tmp_path / "report.md"
    validation.write(rows, "quick", out, [])
    text = out.read_text()
    assert "- **Friction: claim** computed reason" in text
    assert "**Death: claim**" not in text.split("## Where we disagree")[1].split("## Pictures")[0]


def test_kept_pictures_are_the_linked_ones_and_each_runs_own_set():
    # rows with and without their own reason (the --keep path once failed on the former)
    rows = [("Friction: c", "m", "partly", "![mu200-types.png](friction/expected/mu200-types.png)", "why"),
            ("Areas: c", "m", "partly", "![mu0-areas.png](friction/expected/mu0-areas.png)"),
            ("Forces: c", "m", "not run", None)]
    wanted = validation.pictures_to_keep(rows, ["mu0", "mu200"])
    assert {"mu200-types.png", "mu0-areas.png", "mu0-forces.png", "mu200-strain-closeup.png"} <= wanted
    assert "mixture-types.png" in validation.pictures_to_keep([], ["."])
    assert not any(name.startswith("soft-only") for name in wanted)


def test_scenes_not_run_are_reported_as_such(tmp_path):
    rows, cycles = validation.report("nosuchsize")
    assert cycles == [] and len(rows) == sum(len(c) for c in validation.CLAIMS.values())
    assert {v for _, _, v, *_ in rows} == {"not run"}
    out = tmp_path / "report.md"
    validation.write(rows, "nosuchsize", out, cycles)
    text = out.read_text()
    assert text.count("| not run |") == len(rows)
    assert "Where we disagree" not in text


def test_reasons_written_for_the_ramp_are_left_out_for_another_law(tmp_path):
    rows = [("Areas: claim", "measured", "partly", None)]
    out = tmp_path / "report.md"
    validation.write(rows, "quick", out, [("friction", 0.2, "constant")])
    text = out.read_text()
    assert "(197 us, law constant)" in text
    assert "squeezed" not in text and "used law constant" in text
    validation.write(rows, "quick", out, [("friction", 5.0, "ramp")])
    text = out.read_text()
    assert "(5.0 division cycles, 4925 us)" in text and "- **Areas: claim** The growing tissue" in text


def test_growth_law_is_read_from_the_log(tmp_path):
    (tmp_path / "log.lammps").write_text(
        'if "${law} == ramp" then "fix p all epicell/pressure law ramp type * 0 100 ${rate}"\n'
        "fix         p all epicell/pressure law ${law} file ${params} stiff soft\n"
        "fix         p all epicell/pressure law tissue file x.params stiff soft\n")
    assert validation.growth_law(tmp_path) == "tissue"
    (tmp_path / "log.lammps").write_text("fix p all epicell/pressure type * 100\n")
    assert validation.growth_law(tmp_path) == "constant"
    # a log from before the laws: the four-number form was the ramp
    (tmp_path / "log.lammps").write_text("fix p all epicell/pressure type * 0.0 100.0 0.025\n")
    assert validation.growth_law(tmp_path) == "ramp"

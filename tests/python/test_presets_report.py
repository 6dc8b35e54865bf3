# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/presets_report.py on synthetic seeds whose differences are known: a preset
inside its margin is equivalent, a biased one is flagged, the friction's known effect shows
the test's power, and a measure the table lacks is not measured."""
import importlib.util
import json
from pathlib import Path

import numpy as np

from synthetic import write_table

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("presets_report", ROOT / "tools" / "report" / "presets_report.py")
report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(report)


def test_equivalent_biased_and_power(tmp_path):
    rules = {"level": 0.90, "first_seed": 7,
             "pairs": [{"scene": "friction", "mu": "0", "preset": "faster"},
                       {"scene": "friction", "mu": "200", "preset": "fast"}],
             "measures": [{"measure": "living", "effect": "relative", "margin": 0.05, "why": "w"},
                          {"measure": "tail_share", "effect": "difference", "margin": 0.005, "why": "w"}]}
    rng = np.random.default_rng(2)
    rows = []
    for seed in range(7, 19):
        def row(ens, living, tail):
            rows.append({"ensemble": ens, "seed": seed, "living": living, "tail_share": tail, "cpu_s": 1})
        row("friction-quick-mu0", 900 + rng.normal(0, 5), 0.030 + rng.normal(0, 0.0005))
        row("friction-quick-mu0-faster", 900 + rng.normal(0, 5), 0.030 + rng.normal(0, 0.0005))
        # mu = 200: 15% fewer cells (the power test must flag it); its preset biased by +10%
        row("friction-quick-mu200", 765 + rng.normal(0, 5), 0.030 + rng.normal(0, 0.0005))
        row("friction-quick-mu200-fast", 842 + rng.normal(0, 5), 0.030 + rng.normal(0, 0.0005))
    data = tmp_path / "quick.csv"
    write_table(data, rows)
    (tmp_path / "rules.json").write_text(json.dumps(rules))
    out = tmp_path / "p.json"
    assert report.main(["--size", "quick", "--rules", str(tmp_path / "rules.json"), "--data", str(data),
                        "--json", str(out), "--page", str(tmp_path / "p.md")]) == 0
    got = {(e["mu"], e["measure"]): e for e in json.loads(out.read_text())["comparisons"]}
    assert got[("0", "living")]["test"]["verdict"] == "equivalent"
    assert got[("0", "living")]["power"]["verdict"] == "not equivalent"
    assert got[("200", "living")]["test"]["verdict"] == "not equivalent"
    assert got[("0", "tail_share")]["test"]["verdict"] == "equivalent"
    # the friction does not move the tail here: the power test cannot flag it
    assert got[("0", "tail_share")]["power"]["verdict"] != "not equivalent"
    assert got[("0", "living")]["test"]["seeds"] == 12
    assert "friction, 200, fast | living" in (tmp_path / "p.md").read_text()


def test_a_stopped_registered_seed_makes_the_pair_not_run(tmp_path):
    """With registered seeds (last_seed), a preset that lacks one of them is "not run" on
    every measure, naming the stopped run and its error, instead of being compared on the
    seeds that happened to finish; the other pair, complete, is judged as before."""
    rules = {"level": 0.90, "first_seed": 7, "last_seed": 12,
             "pairs": [{"scene": "friction", "mu": "0", "preset": "faster"},
                       {"scene": "friction", "mu": "200", "preset": "fast"}],
             "measures": [{"measure": "living", "effect": "relative", "margin": 0.05, "why": "w"}]}
    rng = np.random.default_rng(3)
    rows = []
    for seed in range(7, 13):
        for ens, mean in (("friction-quick-mu0", 900), ("friction-quick-mu0-faster", 900),
                          ("friction-quick-mu200", 765), ("friction-quick-mu200-fast", 765)):
            if ens.endswith("fast") and seed == 12:
                continue    # this run stopped
            rows.append({"ensemble": ens, "seed": seed, "living": mean + rng.normal(0, 3), "cpu_s": 1})
    data = tmp_path / "quick.csv"
    write_table(data, rows)
    stopped = tmp_path / "stopped.csv"
    stopped.write_text("ensemble,seed,step,error\nfriction-quick-mu200-fast,12,4530,"
                       "the bond between atoms 1 and 2 is 4.84 times its rest length\n")
    (tmp_path / "rules.json").write_text(json.dumps(rules))
    out = tmp_path / "p.json"
    args = ["--size", "quick", "--rules", str(tmp_path / "rules.json"), "--data", str(data),
            "--json", str(out), "--page", str(tmp_path / "p.md")]
    assert report.main(args + ["--stopped", str(stopped)]) == 0
    got = {e["mu"]: e for e in json.loads(out.read_text())["comparisons"]}
    assert got["0"]["test"]["verdict"] == "equivalent"
    assert got["200"]["test"]["verdict"] == "not run"
    assert "friction-quick-mu200-fast seed 12 stopped at step 4530" in got["200"]["test"]["why"]
    assert "4.84 times" in (tmp_path / "p.md").read_text()
    # without the stopped list the gap is still refused, as a seed not in the data
    assert report.main(args) == 0
    got = {e["mu"]: e for e in json.loads(out.read_text())["comparisons"]}
    assert got["200"]["test"]["verdict"] == "not run"
    assert "seed 12 not in the data" in got["200"]["test"]["why"]

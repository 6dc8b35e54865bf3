# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/design_check.py: the half-widths a design will have, against the t interval
they stand for, and a design whose A/A control cannot fail flagged as such, with the least
seed count at which it could."""
import hashlib
import json
import math

import numpy as np
import pytest
from scipy import stats

from synthetic import write_table

import reporttools

design = reporttools.load("design_check")


def test_half_widths_are_t_intervals():
    assert math.isclose(design.half_width(2.0, 9), stats.t.ppf(0.975, 8) * 2.0 / 3.0)
    # Welch with equal spreads and counts: df = 2(n - 1)
    assert math.isclose(design.half_width(1.0, 5, 1.0, 5), stats.t.ppf(0.975, 8) * math.sqrt(0.4))
    assert design.least_n(lambda n: n >= 11, 4) == 11


def test_the_plans_mirror_the_verdicts_intervals():
    """At the pilot's own seed count, a plan's half-width is the one epicell2d.verdicts gives
    the pilot itself: a value, a relative effect of independent seeds (on the log scale) and a
    paired relative effect (the mean per-seed log ratio)."""
    rng = np.random.default_rng(3)
    a, b = list(1000 + rng.normal(0, 30, 10)), list(900 + rng.normal(0, 30, 10))
    iv = design.verdicts.mean_interval(a)
    assert math.isclose(design.one_sample(a).half(10, 0.95), iv.hi - iv.effect)
    rel = design.verdicts.relative_interval(a, b)
    plan = design.two_samples(a, b, True)
    assert math.isclose(plan.effect, math.log1p(rel.effect))
    assert math.isclose(plan.half(10, 0.95), math.log1p(rel.hi) - plan.effect, rel_tol=1e-9)
    pair = design.verdicts.paired_interval(a, b, relative=True)
    pplan = design.paired(a, b, True)
    assert math.isclose(pplan.half(10, 0.95), math.log1p(pair.hi) - pplan.effect, rel_tol=1e-9)


def test_an_aa_control_too_noisy_for_its_threshold_is_flagged(tmp_path):
    rng = np.random.default_rng(2)
    rows = []
    for seed in range(1, 13):
        for ens, mean in (("friction-quick-mu0", 1100.0), ("friction-quick-mu200", 1000.0)):
            rows.append({"ensemble": ens, "seed": seed, "living": mean + rng.normal(0, 40.0), "cpu_s": 1})
    pilot = tmp_path / "pilot.csv"
    write_table(pilot, rows)
    claim = {"id": "count", "paper": "p", "measure": "living", "condition": "friction-mu0",
             "reference": "friction-mu200", "effect": "relative", "side": "above", "threshold": 0.05,
             "control": {"kind": "aa", "split": "half", "why": "w"}}
    rules = tmp_path / "rules.json"
    for n, fails in ((4, False), (40, True)):
        rules.write_text(json.dumps({"level": 0.95, "seeds": {"quick": [13, 12 + n]}, "claims": [claim]}))
        page = tmp_path / f"d{n}.md"
        assert design.main(["--rules", str(rules), "--pilot", str(pilot), "--page", str(page)]) == 0
        table, seeds = design.verdicts.read_measures(pilot)
        row = design.check(claim, table, seeds, "quick", n, 0.95)
        assert row["control_can_fail"] is fails
        # the control's half-width: about 4% spread over n/2 against n/2 seeds, on the log
        # scale of the condition's own mean
        sd = np.std(table["friction-quick-mu0"]["living"], ddof=1)
        want = design.half_width(sd, n // 2, sd, n - n // 2, 0.95, np.mean(table["friction-quick-mu0"]["living"]))
        assert math.isclose(row["control_h"], want)
        assert row["control_least_n"] is not None and (row["control_least_n"] <= n) is fails
        assert ("**no**" in page.read_text()) is not fails


def test_the_conditions_ask_for_the_seeds_of_their_most_demanding_claim(tmp_path):
    """The per-condition summary: a condition runs the most seeds any claim on it registers,
    needs the most seeds any of its claims or controls needs, and costs n times the pilot's
    mean CPU time per run."""
    rng = np.random.default_rng(5)
    rows = []
    for seed in range(1, 9):
        rows.append({"ensemble": "friction-paper-mu0", "seed": seed, "living": 1100 + rng.normal(0, 40.0),
                     "cpu_s": 600.0})
        rows.append({"ensemble": "friction-paper-mu200", "seed": seed, "living": 1000 + rng.normal(0, 40.0),
                     "cpu_s": 1200.0})
    pilot = tmp_path / "pilot.csv"
    write_table(pilot, rows)
    count = {"id": "count", "paper": "p", "measure": "living", "condition": "friction-mu0",
             "reference": "friction-mu200", "effect": "relative", "side": "above", "threshold": 0.05,
             "pairing": "seed", "control": {"kind": "aa", "split": "half", "why": "w"},
             "seeds": {"paper": [13, 24]}}
    level = {"id": "level", "paper": "p", "measure": "living", "condition": "friction-mu200",
             "effect": "value", "side": "above", "threshold": 500.0,
             "control": {"kind": "condition", "condition": "friction-mu0-soft", "why": "w"}}
    rules = {"level": 0.95, "seeds": {"paper": [13, 20]}, "claims": [count, level]}
    table, seeds = design.verdicts.read_measures(pilot)
    rows_ = [design.check(c, table, seeds, "paper", n, 0.95) for c, n in ((count, 12), (level, 8))]
    conds = design.per_condition(rules["claims"], rows_, "paper", table)
    assert conds["friction-paper-mu0"]["runs"] == 12 and conds["friction-paper-mu200"]["runs"] == 12
    want = max(rows_[0]["least_n"], rows_[0]["control_least_n"])
    assert conds["friction-paper-mu0"]["least_n"] == want
    assert conds["friction-paper-mu0"]["cpu_s"] == 600.0
    assert conds["friction-paper-mu0-soft"]["no_pilot"] == ["level"]
    (tmp_path / "rules.json").write_text(json.dumps(rules))
    page = tmp_path / "d.md"
    assert design.main(["--size", "paper", "--rules", str(tmp_path / "rules.json"), "--pilot", str(pilot),
                        "--page", str(page)]) == 0
    text = page.read_text()
    # mu = 0 at 12 runs of 10 min: 2 h; mu = 200 at 12 runs of 20 min: 4 h
    assert "| friction-paper-mu0 | 12 | 10 | 2 |" in text and "| friction-paper-mu200 | 12 | 20 | 4 |" in text


def test_a_preset_can_be_equivalent_only_where_the_seeds_resolve_its_margin(tmp_path):
    """The presets' part of the check. Without a preset pilot, at best (no bias, the
    default's 2% spread for both): a 1% margin needs about 66 seeds (at zero bias the power
    is 80% when (t + 1.28) se reaches the margin), a 10% margin is met at 8. With a paired
    pilot of the preset whose seeds move with the default's, the same 1% margin is met at
    far fewer seeds; a pilot bias of 0.8% against it needs more again."""
    rng = np.random.default_rng(9)
    x = rng.normal(0, 1, 10)
    x = 1000 * (1 + 0.02 * (x - x.mean()) / x.std(ddof=1))      # a relative sd of exactly 2%
    rows = [{"ensemble": "friction-paper-mu0", "seed": s, "living": v, "cpu_s": 1} for s, v in enumerate(x, 1)]
    pilot = tmp_path / "pilot.csv"
    write_table(pilot, rows)
    table, seeds = design.verdicts.read_measures(pilot)
    presets = {"level": 0.9, "pairs": [{"scene": "friction", "mu": "0", "preset": "faster"},
                                       {"scene": "tumour", "mu": "0", "preset": "faster"}],
               "measures": [{"measure": "living", "effect": "relative", "margin": m, "why": "w"}
                            for m in (0.01, 0.1)]}
    tight, wide, none, _ = design.preset_rows(presets, table, seeds, "paper", 8)
    assert tight["basis"].startswith("best case") and math.isclose(tight["spread"], 0.02 * math.sqrt(2), rel_tol=1e-9)
    assert tight["enough"] is False and wide["enough"] is True and none["spread"] is None
    k = tight["least_n"]
    power = lambda n: design.equivalence_power(0.0, 0.02 * math.sqrt(2.0 / n), 2 * n - 2, math.log1p(-0.01),
                                               math.log1p(0.01), 0.9)
    assert power(k) >= 0.8 > power(k - 1) and 60 <= k <= 72
    # at zero bias and symmetric bounds the power is 80% where (t + 1.2816) se = margin
    se = 0.004
    t90 = stats.t.ppf(0.95, 20)
    assert math.isclose(design.equivalence_power(0.0, se, 20, -(t90 + 1.2816) * se, (t90 + 1.2816) * se, 0.9),
                        0.8, abs_tol=1e-3)
    # a paired pilot: the preset follows the default's seeds within 0.2%
    for bias, ceiling in ((0.0, 8), (0.008, 40)):
        extra = [{"ensemble": "friction-paper-mu0-faster", "seed": s, "living": v * (1 + bias) * (1 + 0.002 * rng.normal()),
                  "cpu_s": 1} for s, v in enumerate(x, 1)]
        write_table(pilot, rows + extra)
        table, seeds = design.verdicts.read_measures(pilot)
        row = design.preset_rows({**presets, "pairing": "seed"}, table, seeds, "paper", 8)[0]
        assert row["basis"] == "preset pilot, paired" and math.isclose(row["bias"], math.log1p(bias), abs_tol=0.002)
        assert row["least_n"] <= ceiling
        assert (row["least_n"] <= 5) is (bias == 0.0)


def test_a_registration_gets_its_seeds_by_its_own_rule(tmp_path):
    """--register writes the seeds of an extending registration by its seed_rule: a claim that
    decides at 4 seeds still runs the rule's least 5; one whose A/A control needs more than
    the rule's most runs the most, and says its design cannot decide there; a claim without a
    pilot gets no_pilot; the base's rules stay as they were."""
    rng = np.random.default_rng(2)
    rows = []
    for seed in range(1, 9):
        rows.append({"ensemble": "friction-paper-mu0", "seed": seed, "living": 1100 + rng.normal(0, 40.0),
                     "big": 1000 + rng.normal(0, 5.0), "cpu_s": 1})
        rows.append({"ensemble": "friction-paper-mu200", "seed": seed, "living": 1000 + rng.normal(0, 40.0),
                     "big": 1000.0, "cpu_s": 1})
    pilot = tmp_path / "pilot.csv"
    write_table(pilot, rows)
    noisy = {"id": "noisy", "paper": "p", "measure": "living", "condition": "friction-mu0",
             "reference": "friction-mu200", "effect": "relative", "side": "above", "threshold": 0.05,
             "control": {"kind": "aa", "split": "half", "why": "w"}}
    clear = {"id": "clear", "paper": "p", "measure": "big", "condition": "friction-mu0", "effect": "value",
             "side": "above", "threshold": 500.0, "control": {"kind": "measure", "measure": "living", "why": "w"}}
    dark = {"id": "dark", "paper": "p", "measure": "living", "condition": "tumour-mu0", "effect": "value",
            "side": "above", "threshold": 5.0, "control": {"kind": "measure", "measure": "living", "why": "w"}}
    base = {"level": 0.95, "seeds": {"paper": [13, 20]}, "claims": [noisy, clear, dark]}
    (tmp_path / "base.json").write_text(json.dumps(base))
    reg = tmp_path / "reg.json"
    reg.write_text(json.dumps({"extends": "base.json", "seed_rule": {"first": 13, "least": 5, "most": 10,
                                                                   "no_pilot": 8}}))
    page = tmp_path / "d.md"
    assert design.main(["--size", "paper", "--rules", str(reg), "--pilot", str(pilot), "--page", str(page),
                        "--register"]) == 0
    claims = json.loads(reg.read_text())["claims"]
    table, seeds = design.verdicts.read_measures(pilot)
    row = design.check(noisy, table, seeds, "paper", 10, 0.95)
    assert row["control_least_n"] > 10          # the A/A control of a 4% spread against 5%
    assert claims["noisy"]["seeds"] == {"paper": [13, 22]}
    assert "at 10 seeds it cannot" in claims["noisy"]["why_seeds"] and "fail its control" in claims["noisy"]["why_seeds"]
    # the mark verdicts_report lists such a claim by
    assert claims["noisy"]["why_seeds"].endswith(design.verdicts.NO_TEST)
    assert claims["clear"]["why_seeds"].endswith(design.verdicts.NO_TEST)   # its control, living > 500, cannot fail
    assert not claims["dark"]["why_seeds"].endswith(design.verdicts.NO_TEST)  # no pilot: not known to be no test
    # clear shares friction-mu0, which runs 10 seeds for noisy: it is decided on all 10
    assert claims["clear"]["seeds"] == {"paper": [13, 22]}
    assert claims["dark"]["seeds"] == {"paper": [13, 20]} and "no pilot" in claims["dark"]["why_seeds"]
    merged = design.verdicts.load_rules(reg)
    assert [c["threshold"] for c in merged["claims"]] == [0.05, 500.0, 5.0]
    assert "| noisy | 10 |" in page.read_text()
    # what it was set on: the pilot's file, hash and seeds
    record = json.loads(reg.read_text())["pilot"]
    assert record["sha256"] == hashlib.sha256(pilot.read_bytes()).hexdigest()
    assert record["seeds"]["friction-paper-mu0"] == list(range(1, 9))
    # the clear claim decides from few seeds; at the sd's 80% upper limit it needs more
    row = design.check(clear, table, seeds, "paper", 10, 0.95)
    wide = design.check(clear, table, seeds, "paper", 10, 0.95, sd_upper=0.8)
    k = math.sqrt(7 / stats.chi2.ppf(0.2, 7))
    assert math.isclose(wide["claim_h"], row["claim_h"] * k)
    # a pilot that holds a seed of the registered ones is refused
    rows.append({"ensemble": "friction-paper-mu0", "seed": 13, "living": 1100.0, "big": 1000.0, "cpu_s": 1})
    write_table(pilot, rows)
    reg.write_text(json.dumps({"extends": "base.json", "seed_rule": {"first": 13, "least": 5, "most": 10,
                                                                   "no_pilot": 8}}))
    try:
        design.main(["--size", "paper", "--rules", str(reg), "--pilot", str(pilot), "--page", str(page), "--register"])
    except SystemExit as e:
        assert "friction-paper-mu0 seed 13" in str(e)
    else:
        raise AssertionError("a pilot with a registered seed was taken")


def test_a_paired_claim_s_condition_control_is_planned_paired_as_it_is_judged():
    """verdicts_report pairs a paired claim's condition control with the reference seed by
    seed; the design check must plan it so: with seeds that share most of their spread, the
    paired control's half-width is the spread of the per-seed log ratios, far below Welch's."""
    rng = np.random.default_rng(13)
    shared = 1000 * (1 + 0.05 * rng.normal(size=6))
    table = {"friction-paper-mu0": {"m": list(shared * 1.2 * (1 + 0.002 * rng.normal(size=6)))},
             "friction-paper-mu200": {"m": list(shared * (1 + 0.002 * rng.normal(size=6)))},
             "friction-paper-mu0-soft": {"m": list(shared * 1.01 * (1 + 0.002 * rng.normal(size=6)))}}
    seeds = {e: list(range(7, 13)) for e in table}
    claim = {"id": "c", "measure": "m", "condition": "friction-mu0", "reference": "friction-mu200",
             "effect": "relative", "side": "above", "threshold": 0.05, "pairing": "seed",
             "control": {"kind": "condition", "condition": "friction-mu0-soft", "why": "w"}}
    row = design.check(claim, table, seeds, "paper", 8, 0.95)
    d = np.log(np.array(table["friction-paper-mu0-soft"]["m"]) / np.array(table["friction-paper-mu200"]["m"]))
    want = stats.t.ppf(0.975, 7) * d.std(ddof=1) / math.sqrt(8)
    assert math.isclose(row["control_h"], want, rel_tol=1e-9)
    assert row["control_can_fail"] and row["control_least_n"] == 4


def test_the_presets_part_reads_their_seeds_their_pilot_and_the_sd_rule(tmp_path):
    """design_check --presets: the presets' n is their registered span at the size ("seeds":
    {"paper": [13, 22]}: 10), else --preset-seeds; a preset pilot in its own CSV
    (--preset-pilot) is read beside the pilot, and one that repeats an ensemble of the pilot
    is refused; the rules' sd_upper inflates the presets' spread as it does the claims'."""
    assert design.preset_seeds({"seeds": {"paper": [13, 22]}}, "paper", 8) == 10
    assert design.preset_seeds({"seeds": {"paper": [13, 22]}}, "quick", 8) == 8
    rng = np.random.default_rng(4)
    x = 1000 * (1 + 0.02 * rng.normal(size=4))
    pilot, presets_pilot = tmp_path / "pilot.csv", tmp_path / "presets-pilot.csv"
    write_table(pilot, [{"ensemble": "friction-paper-mu0", "seed": s, "living": v, "cpu_s": 1}
                        for s, v in enumerate(x, 7)])
    write_table(presets_pilot, [{"ensemble": "friction-paper-mu0-faster", "seed": s,
                                 "living": v * (1 + 0.003 * rng.normal()), "cpu_s": 1} for s, v in enumerate(x[:3], 7)])
    presets = {"level": 0.9, "pairing": "seed", "seeds": {"paper": [13, 22]},
               "pairs": [{"scene": "friction", "mu": "0", "preset": "faster"}],
               "measures": [{"measure": "living", "effect": "relative", "margin": 0.01, "why": "w"}]}
    (tmp_path / "presets.json").write_text(json.dumps(presets))
    table, seeds = design.verdicts.read_measures(pilot)
    more, more_seeds = design.verdicts.read_measures(presets_pilot)
    plain = design.preset_rows(presets, {**table, **more}, {**seeds, **more_seeds}, "paper", 10)[0]
    wide = design.preset_rows(presets, {**table, **more}, {**seeds, **more_seeds}, "paper", 10, 0.8)[0]
    assert plain["basis"] == wide["basis"] == "preset pilot, paired"
    # 3 paired seeds: df 2, the sd at its 80% upper limit is sqrt(2 / chi2_0.2(2)) = 2.12 times
    assert math.isclose(wide["spread"] / plain["spread"], math.sqrt(2 / stats.chi2.ppf(0.2, 2)), rel_tol=1e-9)
    assert wide["least_n"] > plain["least_n"]
    rules = {"level": 0.95, "seed_rule": {"sd_upper": 0.8}, "claims": []}
    (tmp_path / "rules.json").write_text(json.dumps(rules))
    common = ["--size", "paper", "--rules", str(tmp_path / "rules.json"), "--pilot", str(pilot),
              "--presets", str(tmp_path / "presets.json"), "--page", str(tmp_path / "DESIGN.md")]
    design.main([*common, "--preset-pilot", str(presets_pilot)])
    page = (tmp_path / "DESIGN.md").read_text()
    assert "| friction mu = 0, faster | living | 0.01 | preset pilot, paired |" in page
    assert f"| {wide['n']} |" in page and "80% upper confidence limit" in page
    with pytest.raises(SystemExit, match="in the pilot already"):
        design.main([*common, "--preset-pilot", str(pilot)])
    # new measures of the pilot's own runs are read beside it; the same runs with a value
    # changed, or other seeds, are refused
    remeasured = [{"ensemble": "friction-paper-mu0", "seed": s, "living": v, "cpu_s": 1, "added": 0.5 * s}
                  for s, v in enumerate(x, 7)]
    write_table(tmp_path / "remeasured.csv", remeasured)
    merged, merged_seeds = design.with_more_pilot(table, seeds, *design.verdicts.read_measures(
        tmp_path / "remeasured.csv"), "remeasured.csv")
    assert merged["friction-paper-mu0"]["added"] == [3.5, 4.0, 4.5, 5.0]
    assert merged["friction-paper-mu0"]["living"] == table["friction-paper-mu0"]["living"]
    assert "added" not in table["friction-paper-mu0"]          # the pilot itself is not changed
    only_new = [{"ensemble": r["ensemble"], "seed": r["seed"], "added": r["added"]} for r in remeasured]
    for changed in ([{**remeasured[0], "living": x[0] + 1}] + remeasured[1:], remeasured[:3], only_new):
        write_table(tmp_path / "changed.csv", changed)
        with pytest.raises(SystemExit, match="in the pilot already"):
            design.with_more_pilot(table, seeds, *design.verdicts.read_measures(tmp_path / "changed.csv"), "c")
    # a registration's seeds rest on the one pilot it records
    with pytest.raises(SystemExit, match="--register sets the seeds on --pilot alone"):
        design.main([*common, "--more-pilot", str(presets_pilot), "--register"])


def test_a_precondition_the_pilot_misses_and_a_pilot_without_spread_are_named(tmp_path):
    """A claim whose precondition (verdicts_report: decided as a value claim on the same seeds)
    the pilot cannot meet at n is named on the page, as verdicts_report will call it 'not
    testable'; one whose precondition the pilot clears is not; a measure every pilot seed
    gives the same value of is named as without spread (its power is no power)."""
    rng = np.random.default_rng(8)
    rows = [{"ensemble": "friction-paper-mu0", "seed": s, "living": 1000 + rng.normal(0, 10),
             "flat": 0.0, "grows": 3 + rng.normal(0, 0.1), "shrinks": -0.05 + rng.normal(0, 0.02), "cpu_s": 1}
            for s in range(1, 5)]
    write_table(tmp_path / "pilot.csv", rows)
    table, seeds = design.verdicts.read_measures(tmp_path / "pilot.csv")
    claim = lambda cid, m, pre: {"id": cid, "paper": "p", "measure": m, "condition": "friction-mu0",
                                 "effect": "value", "side": "above", "threshold": 500.0,
                                 "control": {"kind": "measure", "measure": "flat", "why": "w"},
                                 **({"precondition": {"measure": pre, "side": "above", "threshold": 1.0,
                                                      "why": "w"}} if pre else {})}
    claims = [claim("missed", "living", "shrinks"), claim("met", "living", "grows"), claim("still", "flat", None)]
    checked = [design.check(c, table, seeds, "paper", 10, 0.95, 0.8) for c in claims]
    assert checked[0]["precondition"]["holds"] is False and checked[1]["precondition"]["holds"] is True
    assert [r["no_spread"] for r in checked] == [False, False, True]
    text = design.page(checked, "r.json", "pilot.csv", "paper", 0.95)
    missed = text.split("A precondition the pilot does not meet", 1)[1].split("\n\n")[0]
    assert "missed (shrinks of friction-paper-mu0" in missed and "met (" not in missed
    assert "Measures without spread in the pilot" in text and text.rstrip().endswith("still.")


def test_a_twin_control_is_planned_paired_with_its_twin_and_needs_a_pilot_of_it():
    """design_check plans a 'twin' control as verdicts_report judges it: the condition against
    its twin seed by seed (the shared placement spread drops out, so it can fail at few
    seeds where the A/A of independent halves cannot); without 3 pilot seeds of the twin it
    has no pilot, and the rule counts it as needing no_pilot seeds."""
    rng = np.random.default_rng(5)
    place = 1000 * (1 + 0.05 * rng.normal(size=4))
    table = {"friction-paper-mu0": {"living": list(place * 1.02)},
             "friction-paper-mu200": {"living": list(place * (1 + 0.003 * rng.normal(size=4)))},
             "friction-paper-mu0-stream1": {"living": list(place * 1.02 * (1 + 0.003 * rng.normal(size=4)))}}
    seeds = {e: [7, 8, 9, 10] for e in table}
    claim = {"id": "c", "measure": "living", "condition": "friction-mu0", "reference": "friction-mu200",
             "effect": "relative", "side": "above", "threshold": 0.05, "pairing": "seed"}
    twin = design.check({**claim, "control": {"kind": "twin", "condition": "friction-mu0-stream1", "why": "w"}},
                        table, seeds, "paper", 10, 0.95, 0.8)
    aa = design.check({**claim, "control": {"kind": "aa", "split": "half", "why": "w"}},
                      table, seeds, "paper", 10, 0.95, 0.8)
    assert twin["control_can_fail"] and twin["control_least_n"] <= 5 and abs(twin["control_effect"]) < 0.01
    assert not aa["control_can_fail"] and twin["control_h"] < aa["control_h"] / 5
    del table["friction-paper-mu0-stream1"]
    none = design.check({**claim, "control": {"kind": "twin", "condition": "friction-mu0-stream1", "why": "w"}},
                        table, seeds, "paper", 10, 0.95, 0.8)
    assert none["control"] == "no pilot" and "friction-paper-mu0-stream1 has 0 pilot seeds" in none["why_no_pilot"]


def test_power_is_80_percent_where_a_plan_just_clears_and_both_multiply():
    """Plan.power at the effect that clears() just passes, (t + z) se from the threshold, is
    Phi(z) = 80%; a plan without spread is certain; check() gives the claim's and the
    control's power and their product, as the page's 'both' column shows."""
    n, level = 10, 0.95
    se = 0.2 / math.sqrt(n)
    t = stats.t.ppf(0.975, n - 1)
    plan = design.Plan(0.5 + (t + design.POWER_Z) * se + 1e-12, lambda k: 0.2 / math.sqrt(k), lambda k: k - 1, 9)
    assert plan.clears(0.5, n, level, True)
    assert math.isclose(plan.power(0.5, n, level, True), 0.8, abs_tol=1e-3)
    assert plan.power(0.5, n, level, False) < 1e-6
    flat = design.Plan(0.0, lambda k: 0.0, lambda k: k - 1, 9)
    assert flat.power(0.5, n, level, False) == 1.0 and flat.power(0.5, n, level, True) == 0.0
    rng = np.random.default_rng(11)
    table = {"friction-paper-mu0": {"living": list(1000 + rng.normal(0, 20, 4)),
                                    "flat": list(rng.normal(0, 20, 4))}}
    seeds = {"friction-paper-mu0": [1, 2, 3, 4]}
    claim = {"id": "c", "measure": "living", "condition": "friction-mu0", "effect": "value",
             "side": "above", "threshold": 900.0, "control": {"kind": "measure", "measure": "flat", "why": "w"}}
    row = design.check(claim, table, seeds, "paper", 10, level)
    assert 0 <= row["control_power"] <= 1 and 0 <= row["decide_power"] <= 1
    assert math.isclose(row["joint_power"], row["decide_power"] * row["control_power"])

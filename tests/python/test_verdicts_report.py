# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/verdicts_report.py on a synthetic table of per-seed measures whose effects
are known: each claim's verdict and its control's, a claim whose ensemble did not run, and
the summary's numbers all from the table."""
import json
import re

import numpy as np
import pytest

from synthetic import write_table

import reporttools

report = reporttools.load("verdicts_report")


def test_rules_applied_to_known_effects(tmp_path):
    rng = np.random.default_rng(5)
    rows = []
    for seed in range(1, 7):
        # mu = 0: 30% more cells than mu = 200 (claim reproduced, swapped control fails);
        # porosity the same at both frictions (inconclusive: no difference either way);
        # the soft cells form one group, the stiff ones are scattered
        rows.append({"ensemble": "friction-quick-mu0", "seed": seed, "living": 130 + rng.normal(0, 4),
                     "soft_living": 70, "stiff_living": 60, "porosity": 0.08 + rng.normal(0, 0.004),
                     "soft_matrix": 0.95 + rng.normal(0, 0.01), "stiff_matrix": 0.3 + rng.normal(0, 0.05),
                     "cpu_s": 10.0})
        rows.append({"ensemble": "friction-quick-mu200", "seed": seed, "living": 100 + rng.normal(0, 4),
                     "soft_living": 50, "stiff_living": 50, "porosity": 0.08 + rng.normal(0, 0.004),
                     "soft_matrix": 0.9, "stiff_matrix": 0.3, "cpu_s": 10.0})
    data = tmp_path / "quick.csv"
    write_table(data, rows)
    out = tmp_path / "quick.json"
    page = tmp_path / "VERDICTS-quick.md"
    assert report.main(["--size", "quick", "--data", str(data), "--json", str(out), "--page", str(page)]) == 0
    summary = json.loads(out.read_text())
    claims = {c["id"]: c for c in summary["claims"]}
    count = claims["friction-count"]
    assert count["verdict"] == "reproduced" and count["control"]["verdict"] == "not reproduced"
    assert count["control_ok"] and count["seeds"] == 6
    living0 = np.mean([r["living"] for r in rows if r["ensemble"].endswith("mu0")])
    living200 = np.mean([r["living"] for r in rows if r["ensemble"].endswith("mu200")])
    assert abs(count["effect"] - (living0 / living200 - 1)) < 1e-12, "the effect from the table"
    pores = claims["friction-porosity"]
    assert pores["verdict"] in ("not reproduced", "inconclusive")
    matrix = claims["mixture-soft-matrix"]
    assert matrix["verdict"] == "reproduced" and matrix["control"]["verdict"] == "not reproduced"
    assert claims["tumour-growth"]["verdict"] == "not run"
    # measures the table does not hold
    assert claims["forces-on-stiff"]["verdict"] == "not measured"
    assert summary["cpu_s"] == 120.0
    text = page.read_text()
    # each row names its claim by id, then the paper's words: twin claims share the words
    assert "| `friction-count`: more cells at mu = 0 than at mu = 200" in text and "reproduced" in text


def test_first_seed_condition_control_and_difference(tmp_path):
    """A claim decided on seeds from its first_seed only (the earlier seeds, with the opposite
    effect, must not count), a control that is another condition, a difference effect, and
    a control whose condition did not run."""
    rules = {"level": 0.95, "claims": [
        {"id": "peak", "paper": "p", "measure": "m", "condition": "friction-mu0", "effect": "value",
         "side": "below", "threshold": 0.1, "first_seed": 7,
         "control": {"kind": "condition", "condition": "friction-mu0-adiv150", "why": "w"}},
        {"id": "more", "paper": "p", "measure": "m", "condition": "friction-mu0",
         "reference": "friction-mu200", "effect": "difference", "side": "above", "threshold": 0.005,
         "first_seed": 7, "control": {"kind": "swapped", "why": "w"}},
        {"id": "orphan", "paper": "p", "measure": "m", "condition": "friction-mu0", "effect": "value",
         "side": "below", "threshold": 0.1, "first_seed": 7,
         "control": {"kind": "condition", "condition": "friction-mu0-never", "why": "w"}},
    ]}
    rng = np.random.default_rng(9)
    rows = []
    for seed in range(1, 13):
        # seeds 1-6 far from the claim (m = 0.5), seeds 7-12 near 0.03: only the latter count
        m0 = 0.5 if seed < 7 else 0.03 + rng.normal(0, 0.005)
        rows.append({"ensemble": "friction-quick-mu0", "seed": seed, "m": m0, "cpu_s": 1.0})
        rows.append({"ensemble": "friction-quick-mu200", "seed": seed, "m": 0.0 + rng.normal(0, 0.002),
                     "cpu_s": 1.0})
        if seed >= 7:
            rows.append({"ensemble": "friction-quick-mu0-adiv150", "seed": seed,
                         "m": 0.4 + rng.normal(0, 0.02), "cpu_s": 1.0})
    data = tmp_path / "quick.csv"
    write_table(data, rows)
    rules_path = tmp_path / "rules.json"
    rules_path.write_text(json.dumps(rules))
    out = tmp_path / "quick.json"
    assert report.main(["--size", "quick", "--rules", str(rules_path), "--data", str(data),
                        "--json", str(out), "--page", str(tmp_path / "page.md")]) == 0
    claims = {c["id"]: c for c in json.loads(out.read_text())["claims"]}
    peak = claims["peak"]
    assert peak["seeds"] == 6 and peak["seeds_of"]["friction-quick-mu0"] == list(range(7, 13))
    assert peak["verdict"] == "reproduced", "seeds 1-6 (m = 0.5) would have failed it"
    assert peak["control"]["verdict"] == "not reproduced" and peak["control_ok"]
    assert peak["control"]["condition"] == "friction-quick-mu0-adiv150"
    more = claims["more"]
    m0 = np.mean([r["m"] for r in rows if r["ensemble"] == "friction-quick-mu0" and r["seed"] >= 7])
    m200 = np.mean([r["m"] for r in rows if r["ensemble"] == "friction-quick-mu200" and r["seed"] >= 7])
    assert abs(more["effect"] - (m0 - m200)) < 1e-12
    assert more["verdict"] == "reproduced" and more["control"]["verdict"] == "not reproduced"
    orphan = claims["orphan"]
    assert orphan["verdict"] == "reproduced" and orphan["control"]["verdict"] == "not run"
    assert not orphan["control_ok"]
    text = (tmp_path / "page.md").read_text()
    assert "6 (from seed 7)" in text and "not run: no seeds from seed 7 of friction-quick-mu0-never" in text


def test_a_paired_claim_compares_seed_by_seed(tmp_path):
    """With "pairing": "seed" the two conditions are compared on the seeds both have, seed s
    against seed s; a shared per-seed spread that hides a small effect from the independent
    interval no longer does."""
    rules = {"level": 0.95, "claims": [
        {"id": claim_id, "paper": "p", "measure": "living", "condition": "friction-mu0",
         "reference": "friction-mu200", "effect": "relative", "side": "above", "threshold": 0.01,
         **extra, "control": {"kind": "swapped", "why": "w"}}
        for claim_id, extra in (("paired", {"pairing": "seed"}), ("independent", {}))]}
    rng = np.random.default_rng(21)
    rows = []
    for seed in range(1, 11):
        shared = rng.normal(0, 40)
        rows.append({"ensemble": "friction-quick-mu0", "seed": seed, "living": 900 + shared + rng.normal(0, 2),
                     "cpu_s": 1.0})
        if seed != 10:      # seed 10 of mu = 200 missing: the pairs use seeds 1-9
            rows.append({"ensemble": "friction-quick-mu200", "seed": seed,
                         "living": 873 + shared + rng.normal(0, 2), "cpu_s": 1.0})
    data = tmp_path / "quick.csv"
    write_table(data, rows)
    (tmp_path / "rules.json").write_text(json.dumps(rules))
    out = tmp_path / "q.json"
    assert report.main(["--size", "quick", "--rules", str(tmp_path / "rules.json"), "--data", str(data),
                        "--json", str(out), "--page", str(tmp_path / "q.md")]) == 0
    claims = {c["id"]: c for c in json.loads(out.read_text())["claims"]}
    paired, independent = claims["paired"], claims["independent"]
    assert paired["pairing"] == "seed" and independent["pairing"] == "independent"
    assert paired["seeds_of"]["friction-quick-mu0"] == list(range(1, 10)) and paired["seeds"] == 9
    assert paired["verdict"] == "reproduced" and paired["control"]["verdict"] == "not reproduced"
    assert independent["verdict"] == "inconclusive", "the shared spread hides a 3% effect from Welch"
    assert paired["hi"] - paired["lo"] < 0.2 * (independent["hi"] - independent["lo"])


def test_an_aa_control_is_the_condition_against_itself(tmp_path):
    """An 'aa' control compares the claim's condition with itself on disjoint seeds: with
    little placement noise it comes out not reproduced; with noise as large as the claimed
    effect it does not, and the claim is then not decided."""
    def run(noise):
        rules = {"level": 0.95, "claims": [
            {"id": "count", "paper": "p", "measure": "living", "condition": "friction-mu0",
             "reference": "friction-mu200", "effect": "relative", "side": "above", "threshold": 0.05,
             "control": {"kind": "aa", "split": 7, "why": "w"}}]}
        rng = np.random.default_rng(33)     # a draw whose noisy A/A interval straddles 5%
        rows = []
        for seed in range(1, 13):
            rows.append({"ensemble": "friction-quick-mu0", "seed": seed,
                         "living": 1000 + rng.normal(0, noise), "cpu_s": 1.0})
            rows.append({"ensemble": "friction-quick-mu200", "seed": seed,
                         "living": 850 + rng.normal(0, noise), "cpu_s": 1.0})
        data = tmp_path / f"q{noise}.csv"
        write_table(data, rows)
        (tmp_path / "rules.json").write_text(json.dumps(rules))
        out = tmp_path / f"q{noise}.json"
        assert report.main(["--size", "quick", "--rules", str(tmp_path / "rules.json"), "--data", str(data),
                            "--json", str(out), "--page", str(tmp_path / "q.md")]) == 0
        return json.loads(out.read_text())["claims"][0]
    quiet = run(5.0)
    assert quiet["verdict"] == "reproduced" and quiet["control"]["verdict"] == "not reproduced"
    assert quiet["control"]["seeds"] == 6 and quiet["control"]["split"] == 7 and quiet["control_ok"]
    noisy = run(120.0)
    assert noisy["control"]["verdict"] != "not reproduced" and not noisy["control_ok"]


def _report(tmp_path, rules, rows, tag):
    data = tmp_path / f"{tag}.csv"
    write_table(data, rows)
    (tmp_path / f"{tag}-rules.json").write_text(json.dumps(rules))
    out = tmp_path / f"{tag}.json"
    assert report.main(["--size", "quick", "--rules", str(tmp_path / f"{tag}-rules.json"), "--data", str(data),
                        "--json", str(out), "--page", str(tmp_path / f"{tag}.md")]) == 0
    return {c["id"]: c for c in json.loads(out.read_text())["claims"]}, (tmp_path / f"{tag}.md").read_text()


def test_registered_seeds_decide_all_at_once(tmp_path):
    """rules-v2's registered seeds: the claim is decided on exactly seeds 13-20 (the earlier
    seeds, with the opposite effect, do not count), its 'aa' control splits them in half
    (13-16 against 17-20), and with one registered seed missing the claim is not run, however
    clear the others are (no look at a part of the seeds)."""
    rules = {"level": 0.95, "seeds": {"quick": [13, 20]}, "claims": [
        {"id": "count", "paper": "p", "measure": "living", "condition": "friction-mu0",
         "reference": "friction-mu200", "effect": "relative", "side": "above", "threshold": 0.05,
         "control": {"kind": "aa", "split": "half", "why": "w"}}]}
    rng = np.random.default_rng(4)
    rows = []
    for seed in range(1, 21):
        gain = 1.3 if seed >= 13 else 0.7      # the pilot seeds have the opposite effect
        rows.append({"ensemble": "friction-quick-mu0", "seed": seed, "living": 1000 * gain + rng.normal(0, 5),
                     "cpu_s": 1.0})
        rows.append({"ensemble": "friction-quick-mu200", "seed": seed, "living": 1000 + rng.normal(0, 5),
                     "cpu_s": 1.0})
    claims, _ = _report(tmp_path, rules, rows, "all")
    c = claims["count"]
    assert c["verdict"] == "reproduced" and c["seeds"] == 8 and c["last_seed"] == 20
    assert c["seeds_of"]["friction-quick-mu0"] == list(range(13, 21))
    assert c["control"]["split"] == 17 and c["control"]["seeds"] == 4
    assert c["control"]["verdict"] == "not reproduced" and c["control_ok"]
    partial = [r for r in rows if not (r["ensemble"] == "friction-quick-mu200" and r["seed"] == 18)]
    claims, _ = _report(tmp_path, rules, partial, "part")
    assert claims["count"]["verdict"] == "not run" and "7 of 8" in claims["count"]["why"]
    # with the list of stopped runs (measures.py --stopped) the reason names the stop
    stopped = tmp_path / "stopped.csv"
    stopped.write_text("ensemble,seed,step,error\nfriction-quick-mu200,18,9983,a bond 4.84 times its rest length\n")
    write_table(tmp_path / "part.csv", partial)
    assert report.main(["--size", "quick", "--rules", str(tmp_path / "part-rules.json"), "--data",
                        str(tmp_path / "part.csv"), "--stopped", str(stopped), "--json", str(tmp_path / "s.json"),
                        "--page", str(tmp_path / "s.md")]) == 0
    why = json.loads((tmp_path / "s.json").read_text())["claims"][0]["why"]
    assert "stopped: friction-quick-mu200 seed 18 at step 9983 (a bond 4.84 times" in why


def test_a_precondition_makes_a_claim_not_testable(tmp_path):
    """A claim with a precondition (the stiff cells proliferate) is decided only where the
    precondition is reproduced: a clustered-stiff table without stiff growth is 'not testable',
    not 'reproduced', and the page counts it."""
    pre = {"measure": "stiff_doublings", "side": "above", "threshold": 1.0, "why": "stiff cells must proliferate"}
    rules = {"level": 0.95, "claims": [
        {"id": "nets", "paper": "p", "measure": "stiff_nn_ratio", "condition": "friction-mu0", "effect": "value",
         "side": "below", "threshold": 0.8, "precondition": pre,
         "control": {"kind": "measure", "measure": "shuffled_stiff_nn_ratio", "why": "w"}}]}
    rng = np.random.default_rng(8)

    def rows(doublings):
        return [{"ensemble": "friction-quick-mu0", "seed": s, "stiff_nn_ratio": 0.3 + rng.normal(0, 0.02),
                 "shuffled_stiff_nn_ratio": 1.0 + rng.normal(0, 0.02),
                 "stiff_doublings": doublings + rng.normal(0, 0.05), "cpu_s": 1.0} for s in range(1, 9)]
    claims, text = _report(tmp_path, rules, rows(0.0), "flat")
    c = claims["nets"]
    assert c["verdict"] == "not testable" and c["precondition"]["verdict"] == "not reproduced"
    assert "not testable (a precondition of the claim does not hold): 1" in text
    claims, _ = _report(tmp_path, rules, rows(2.0), "grown")
    c = claims["nets"]
    assert c["verdict"] == "reproduced" and c["precondition"]["verdict"] == "reproduced" and c["control_ok"]


def test_a_registration_that_extends_a_rules_file_sets_only_its_seeds(tmp_path):
    """A paper-size registration ("extends": the quick rules) decides the base's claims on the
    seeds it registers at its size, the claim's own seeds winning over a base's last_seed
    (rules-v2's tumour claims register 13-48 at any size); it cannot change a claim's rule
    or name a claim the base does not have."""
    base = {"level": 0.95, "seeds": {"quick": [13, 20], "paper": [13, 20]}, "claims": [
        {"id": "count", "paper": "p", "measure": "living", "condition": "friction-mu0", "effect": "value",
         "side": "above", "threshold": 900.0, "last_seed": 48,
         "control": {"kind": "measure", "measure": "dead", "why": "w"}}]}
    (tmp_path / "base.json").write_text(json.dumps(base))
    rng = np.random.default_rng(6)
    rows = [{"ensemble": "friction-paper-mu0", "seed": s, "living": 1000 + rng.normal(0, 5),
             "dead": 10 + rng.normal(0, 1), "cpu_s": 1.0} for s in range(13, 25)]
    data = tmp_path / "paper.csv"
    write_table(data, rows)

    def run(ext, tag):
        (tmp_path / f"{tag}.json").write_text(json.dumps(ext))
        assert report.main(["--size", "paper", "--rules", str(tmp_path / f"{tag}.json"), "--data", str(data),
                            "--json", str(tmp_path / f"{tag}-out.json"), "--page", str(tmp_path / f"{tag}.md")]) == 0
        return json.loads((tmp_path / f"{tag}-out.json").read_text())["claims"][0]
    # the base alone: the claim's last_seed 48 applies at the paper size, whose runs stop at 24
    alone = run({"extends": "base.json"}, "alone")
    assert alone["verdict"] == "not run" and "12 of 36" in alone["why"]
    ext = {"extends": "base.json", "about": "the paper size's registration",
           "claims": {"count": {"seeds": {"paper": [13, 22]}, "why_seeds": "the design check"}}}
    c = run(ext, "ext")
    assert c["verdict"] == "reproduced" and c["seeds"] == 10 and c["last_seed"] == 22
    assert c["seeds_of"]["friction-paper-mu0"] == list(range(13, 23))
    rules = report.verdicts.load_rules(tmp_path / "ext.json")
    assert rules["about"] == "the paper size's registration" and rules["claims"][0]["threshold"] == 900.0
    for bad, words in (({"count": {"threshold": 800.0}}, "a changed rule is a new claim"),
                       ({"counts": {"seeds": {"paper": [13, 22]}}}, "not claims of base.json")):
        (tmp_path / "bad.json").write_text(json.dumps({"extends": "base.json", "claims": bad}))
        with pytest.raises(SystemExit, match=re.escape(words)):
            report.verdicts.load_rules(tmp_path / "bad.json")


def test_a_control_condition_needs_every_registered_seed_too(tmp_path):
    """With seeds a registration gives the claim (rules-paper.json's per-claim seeds), a
    control that is another condition is run on all of them or not at all: one seed of the
    control condition missing makes the control 'not run' (so the claim is not decided),
    instead of a control on the seeds that happened to finish."""
    rules = {"level": 0.95, "claims": [
        {"id": "peak", "paper": "p", "measure": "m", "condition": "friction-mu0", "effect": "value",
         "side": "below", "threshold": 0.1, "seeds": {"quick": [13, 18]},
         "control": {"kind": "condition", "condition": "friction-mu0-adiv200", "why": "w"}}]}
    rng = np.random.default_rng(11)
    rows = [{"ensemble": e, "seed": s, "m": mean + rng.normal(0, 0.01), "cpu_s": 1.0}
            for s in range(13, 19) for e, mean in (("friction-quick-mu0", 0.0), ("friction-quick-mu0-adiv200", 0.5))]
    claims, _ = _report(tmp_path, rules, rows, "whole")
    assert claims["peak"]["verdict"] == "reproduced" and claims["peak"]["control_ok"]
    assert claims["peak"]["seeds_of"]["friction-quick-mu0-adiv200"] == list(range(13, 19))
    part = [r for r in rows if not (r["ensemble"].endswith("adiv200") and r["seed"] == 15)]
    claims, page = _report(tmp_path, rules, part, "part")
    c = claims["peak"]
    assert c["control"]["verdict"] == "not run" and not c["control_ok"]
    assert "not every registered seed 13-18 of friction-quick-mu0-adiv200 is in the data (5 of 6)" in c["control"]["why_not"]


def test_an_extension_cannot_change_the_rules_of_every_claim(tmp_path):
    """An extending file that would change a key every claim is decided by (the level, the
    definitions) or the seeds its base registers at a size is refused; a new size's seeds are
    taken."""
    base = {"level": 0.95, "definitions": {"a": "b"}, "seeds": {"quick": [13, 32]}, "claims": []}
    (tmp_path / "base.json").write_text(json.dumps(base))
    for ext, words in (({"level": 0.9}, "may not change level"),
                       ({"definitions": {"a": "c"}}, "may not change definitions"),
                       ({"seeds": {"quick": [13, 20]}}, "the seeds of the quick size are registered")):
        (tmp_path / "x.json").write_text(json.dumps({"extends": "base.json", **ext}))
        with pytest.raises(SystemExit, match=re.escape(words)):
            report.verdicts.load_rules(tmp_path / "x.json")
    (tmp_path / "x.json").write_text(json.dumps({"extends": "base.json", "seeds": {"paper": [13, 20]}, "level": 0.95}))
    assert report.verdicts.load_rules(tmp_path / "x.json")["seeds"] == {"paper": [13, 20]}


def test_a_claim_registered_as_no_test_is_listed_with_its_verdict(tmp_path):
    """A registration's why_seeds that ends in verdicts.NO_TEST (design_check --register: at
    its seeds the claim cannot decide or its control cannot fail) travels to the summary and
    is listed under the page's table with the claim's verdict; a claim the design check
    passed is not listed, and a report of rules without why_seeds has no such list."""
    rng = np.random.default_rng(3)
    rows = [{"ensemble": "friction-quick-mu0", "seed": s, "living": 1000 + rng.normal(0, 5),
             "dead": 10 + rng.normal(0, 1), "cpu_s": 1.0} for s in range(13, 19)]
    claim = lambda cid, why: {"id": cid, "paper": "p", "measure": "living", "condition": "friction-mu0",
                              "effect": "value", "side": "above", "threshold": 900.0,
                              "seeds": {"quick": [13, 18]}, "control": {"kind": "measure", "measure": "dead", "why": "w"},
                              **({"why_seeds": why} if why else {})}
    weak = "decides from 4 seeds, its control fails from 26; at 6 seeds it cannot fail its control" + report.verdicts.NO_TEST
    rules = {"level": 0.95, "claims": [claim("weak", weak), claim("fine", "decides from 4 seeds"), claim("bare", None)]}
    claims, page = _report(tmp_path, rules, rows, "marked")
    assert claims["weak"]["why_seeds"] == weak and "why_seeds" not in claims["bare"]
    listed = page.split("Registered as no test at their seeds", 1)[1]
    assert listed.startswith(" (1 of 3") and f"weak (reproduced; {weak})" in listed and "fine (" not in listed
    _, plain_page = _report(tmp_path, {**rules, "claims": [claim("bare", None)]}, rows, "plain")
    assert "Registered as no test" not in plain_page


def test_a_twin_control_compares_the_condition_with_its_twin_seed_by_seed(tmp_path):
    """A paired claim's 'twin' control: its condition against the same placements with another
    division stream (ensemble.py --stream 1), seed by seed. With a placement spread of 5%
    shared by a seed's runs and 0.5% between the twin streams, a 10% effect is reproduced and
    the twin (the same physics) comes out not reproduced, with an interval a fraction of the
    A/A split's (independent halves, whose interval spans the 5% spread); a missing twin seed makes the control
    'not run'; an unpaired claim cannot take a twin control. A new claim of an extending
    registration ("new_claims") is judged with the base's; its id must be new."""
    rng = np.random.default_rng(21)
    place = 1000 * (1 + 0.05 * rng.normal(size=10))
    rows = []
    for k, s in enumerate(range(13, 23)):
        for e, gain in (("friction-quick-mu0", 1.10), ("friction-quick-mu0-stream1", 1.10), ("friction-quick-mu200", 1.0)):
            rows.append({"ensemble": e, "seed": s, "living": place[k] * gain * (1 + 0.005 * rng.normal()), "cpu_s": 1.0})
    claim = {"id": "count", "paper": "p", "measure": "living", "condition": "friction-mu0",
             "reference": "friction-mu200", "effect": "relative", "side": "above", "threshold": 0.05,
             "pairing": "seed", "seeds": {"quick": [13, 22]}}
    twin = {**claim, "id": "count-twin", "control": {"kind": "twin", "condition": "friction-mu0-stream1", "why": "w"}}
    aa = {**claim, "control": {"kind": "aa", "split": "half", "why": "w"}}
    base = {"level": 0.95, "claims": [aa]}
    (tmp_path / "base.json").write_text(json.dumps(base))
    (tmp_path / "reg.json").write_text(json.dumps({"extends": "base.json", "new_claims": [twin]}))
    write_table(tmp_path / "d.csv", rows)
    assert report.main(["--size", "quick", "--rules", str(tmp_path / "reg.json"), "--data", str(tmp_path / "d.csv"),
                        "--json", str(tmp_path / "o.json"), "--page", str(tmp_path / "o.md")]) == 0
    got = {c["id"]: c for c in json.loads((tmp_path / "o.json").read_text())["claims"]}
    assert got["count"]["verdict"] == got["count-twin"]["verdict"] == "reproduced"
    assert got["count-twin"]["control"]["verdict"] == "not reproduced" and got["count-twin"]["control_ok"]
    assert got["count-twin"]["control"]["seeds"] == 10 and abs(got["count-twin"]["control"]["effect"]) < 0.01
    width = lambda c: c["control"]["hi"] - c["control"]["lo"]
    assert width(got["count"]) > 5 * width(got["count-twin"])     # the A/A of independent halves
    # one twin seed missing: not run, however clear the others
    claims, _ = _report(tmp_path, {"level": 0.95, "claims": [twin]},
                        [r for r in rows if not (r["ensemble"].endswith("stream1") and r["seed"] == 17)], "short")
    assert claims["count-twin"]["control"]["verdict"] == "not run" and "9 of 10" in claims["count-twin"]["control"]["why_not"]
    with pytest.raises(SystemExit, match="paired by seed"):
        _report(tmp_path, {"level": 0.95, "claims": [{**twin, "pairing": "independent"}]}, rows, "unpaired")
    (tmp_path / "clash.json").write_text(json.dumps({"extends": "base.json", "new_claims": [{**twin, "id": "count"}]}))
    with pytest.raises(SystemExit, match="an id of its own"):
        report.verdicts.load_rules(tmp_path / "clash.json")

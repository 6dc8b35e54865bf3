# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/presets_report.py on synthetic seeds whose differences are known: a preset
inside its margin is equivalent, a biased one is flagged, the friction's known effect shows
the test's power, and a measure the table lacks is not measured."""
import json

import numpy as np

from synthetic import write_table

import reporttools

report = reporttools.load("presets_report")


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
            if ens.endswith("fast") and seed in (9, 10, 12):
                continue    # 12 stopped; 9 and 10 are not in (yet)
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
    assert "friction-quick-mu200-fast seeds 9-10 not in the data" in got["200"]["test"]["why"]
    assert "4.84 times" in (tmp_path / "p.md").read_text()
    # without the stopped list the gap is still refused, as a seed not in the data
    assert report.main(args) == 0
    got = {e["mu"]: e for e in json.loads(out.read_text())["comparisons"]}
    assert got["200"]["test"]["verdict"] == "not run"
    assert "friction-quick-mu200-fast seeds 9-10, 12 not in the data" in got["200"]["test"]["why"]


def test_a_paper_registration_of_the_presets_sets_the_seeds_of_its_size(tmp_path):
    """A registration that extends the presets' rules ("seeds": {"paper": [13, 17]}) decides
    the paper size's pairs on exactly those seeds (the earlier seeds, biased, do not count;
    one missing makes the pair not run), while the quick size keeps the base's first_seed /
    last_seed."""
    base = {"level": 0.90, "first_seed": 7, "last_seed": 12,
            "pairs": [{"scene": "friction", "mu": "0", "preset": "faster"}],
            "measures": [{"measure": "living", "effect": "relative", "margin": 0.05, "why": "w"}]}
    (tmp_path / "base.json").write_text(json.dumps(base))
    (tmp_path / "paper.json").write_text(json.dumps({"extends": "base.json", "seeds": {"paper": [13, 17]}}))
    rng = np.random.default_rng(8)
    rows = []
    for seed in range(1, 18):
        bias = 1.2 if seed < 13 else 1.0      # the seeds before the registered ones are biased
        for ens, mean in (("friction-paper-mu0", 900), ("friction-paper-mu0-faster", 900 * bias)):
            rows.append({"ensemble": ens, "seed": seed, "living": mean + rng.normal(0, 3), "cpu_s": 1})
    data = tmp_path / "paper.csv"
    write_table(data, rows)

    def verdict(rules, size, data):
        out = tmp_path / "p.json"
        assert report.main(["--size", size, "--rules", str(tmp_path / rules), "--data", str(data),
                            "--json", str(out), "--page", str(tmp_path / "p.md")]) == 0
        return json.loads(out.read_text())["comparisons"][0]["test"]
    got = verdict("paper.json", "paper", data)
    assert got["verdict"] == "equivalent" and got["seeds_of"]["friction-paper-mu0"] == [13, 14, 15, 16, 17]
    write_table(tmp_path / "short.csv", [r for r in rows if not (r["seed"] == 17 and "faster" in r["ensemble"])])
    assert verdict("paper.json", "paper", tmp_path / "short.csv")["verdict"] == "not run"
    # the base's seeds 7-12 at the paper size: the biased seeds
    assert verdict("base.json", "paper", data)["verdict"] == "not equivalent"


def test_pairing_by_seed_removes_the_spread_the_seeds_share(tmp_path):
    """The preset and the default on the same seeds share each seed's placement: with a
    spread between seeds of 5% and 0.2% within a seed, the independent test cannot resolve a
    1.7% margin at 8 seeds, the paired one ("pairing": "seed") calls the preset equivalent;
    a 3% bias is then found (not equivalent) as it must be."""
    rng = np.random.default_rng(12)
    shared = 1000 * (1 + 0.05 * rng.normal(size=8))

    def rows(bias):
        out = []
        for k, seed in enumerate(range(13, 21)):
            out.append({"ensemble": "friction-paper-mu0", "seed": seed, "living": shared[k] * (1 + 0.002 * rng.normal()), "cpu_s": 1})
            out.append({"ensemble": "friction-paper-mu0-faster", "seed": seed,
                        "living": shared[k] * (1 + bias) * (1 + 0.002 * rng.normal()), "cpu_s": 1})
        return out
    rules = {"level": 0.90, "seeds": {"paper": [13, 20]},
             "pairs": [{"scene": "friction", "mu": "0", "preset": "faster"}],
             "measures": [{"measure": "living", "effect": "relative", "margin": 0.016667, "why": "w"}]}

    def verdict(rules, data_rows):
        write_table(tmp_path / "d.csv", data_rows)
        (tmp_path / "r.json").write_text(json.dumps(rules))
        out = tmp_path / "p.json"
        assert report.main(["--size", "paper", "--rules", str(tmp_path / "r.json"), "--data", str(tmp_path / "d.csv"),
                            "--json", str(out), "--page", str(tmp_path / "p.md")]) == 0
        return json.loads(out.read_text())["comparisons"][0]["test"]
    same = rows(0.0)
    assert verdict(rules, same)["verdict"] == "undecided"
    assert "(independent seeds)" in (tmp_path / "p.md").read_text()
    got = verdict({**rules, "pairing": "seed"}, same)
    assert got["verdict"] == "equivalent" and got["pairing"] == "seed"
    # the page says how the seeds were compared
    assert "(paired by seed" in (tmp_path / "p.md").read_text() and "independent" not in (tmp_path / "p.md").read_text()
    assert verdict({**rules, "pairing": "seed"}, rows(0.03))["verdict"] == "not equivalent"

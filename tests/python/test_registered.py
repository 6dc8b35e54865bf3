# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""tools/report/registered.py: the runs a registration asks for, read from its rules: each
condition's seeds span its claims', each condition runs as its name says (the folder
ensemble.py would name it is the ensemble the reports read), and a name it cannot run is
refused."""
import json

import pytest

import reporttools


registered = reporttools.load("registered")
ensemble = reporttools.load("ensemble")


def _claim(cid, cond, ref=None, control=None, seeds=None):
    c = {"id": cid, "paper": "p", "measure": "living", "condition": cond, "effect": "value",
         "side": "above", "threshold": 1.0, "control": control or {"kind": "measure", "measure": "x", "why": "w"}}
    if ref:
        c.update(reference=ref, effect="relative")
    if seeds:
        c["seeds"] = {"paper": seeds}
    return c


@pytest.mark.parametrize("cond", ["friction-mu0", "friction-mu200-soft", "friction-mu0-adiv200",
                                  "tumour-mu0-faster", "friction-mu0-soft-adiv150-fast", "friction-mu0-stream1",
                                  "tumour-mu0-stiff"])
def test_a_condition_runs_into_the_ensemble_the_reports_read(cond):
    args = registered.ensemble_args(cond, "paper")
    scene, rest = args[0], args[1:]
    opts = {"--mu": None, "--tissue": "mixture", "--fidelity": "paper", "--stream": "0"}
    sets = []
    for k, v in zip(rest, rest[1:]):
        if k in opts:
            opts[k] = v
    for i, a in enumerate(rest):
        if a == "--set":
            sets.append((rest[i + 1], rest[i + 2]))
    folder = ensemble.folder_name(scene, "paper", float(opts["--mu"]), opts["--fidelity"], opts["--tissue"], sets,
                                  int(opts["--stream"]))
    assert folder == registered.verdicts.ensemble_name(cond, "paper")
    if "adiv" in cond:
        assert ["--set", "Adiv"] == args[args.index("--set"):args.index("--set") + 2]


def test_an_unknown_part_of_a_condition_is_refused():
    with pytest.raises(SystemExit, match="'stiffer' is neither"):
        registered.ensemble_args("friction-mu0-stiffer", "paper")
    with pytest.raises(SystemExit, match="'kfoo3' is neither"):
        registered.ensemble_args("friction-mu0-kfoo3", "paper")


def test_the_plan_spans_every_claim_on_a_condition(tmp_path, capsys):
    rules = {"level": 0.95, "seeds": {"paper": [13, 20]}, "runs": {"paper": {"var": {"every": 7000}}}, "claims": [
        _claim("a", "friction-mu0", "friction-mu200", {"kind": "aa", "split": "half", "why": "w"}),
        _claim("b", "friction-mu0", control={"kind": "condition", "condition": "friction-mu0-soft", "why": "w"},
               seeds=[13, 24]),
        _claim("c", "tumour-mu0", seeds=[13, 17])]}
    plan = registered.plan(rules, "paper")
    assert plan == {"friction-mu0": (13, 24), "friction-mu0-soft": (13, 24), "friction-mu200": (13, 20),
                    "tumour-mu0": (13, 17)}
    assert list(plan)[0] == "friction-mu0"       # the most claims first
    (tmp_path / "r.json").write_text(json.dumps(rules))
    pilot = tmp_path / "pilot.csv"
    pilot.write_text("ensemble,seed,living,cpu_s\nfriction-paper-mu0,1,5,600\nfriction-paper-mu0,2,5,1200\n")
    assert registered.main(["--rules", str(tmp_path / "r.json"), "--size", "paper", "--out", "/x",
                            "--pilot", str(pilot)]) == 0
    out = capsys.readouterr().out
    # 12 runs of mu = 0 at the pilot's 15 min: 3 CPU h
    assert "# friction-mu0: seeds 13-24 (12 runs), 3.00 CPU h" in out
    assert ("tools/report/ensemble.py friction --size paper --mu 0 --first-seed 13 --seeds 12 --jobs 2 "
            "--var every 7000 --out /x/friction-paper-mu0") in out
    assert "# in all: 3.0 CPU h and the runs of friction-mu0-soft, friction-mu200, tumour-mu0 (no pilot)" in out


def test_per_seed_commands_cover_the_plan_one_seed_each(tmp_path, capsys):
    rules = {"level": 0.95, "seeds": {"paper": [13, 15]}, "claims": [
        _claim("a", "friction-mu0", control={"kind": "condition", "condition": "friction-mu0-soft", "why": "w"})]}
    (tmp_path / "r.json").write_text(json.dumps(rules))
    assert registered.main(["--rules", str(tmp_path / "r.json"), "--size", "paper", "--per-seed"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 6 and all("--seeds 1 --jobs 1" in x for x in lines)
    assert [x.split("--first-seed ")[1].split()[0] for x in lines] == ["13", "14", "15"] * 2


def test_status_counts_the_complete_seeds_and_prices_the_rest(tmp_path, capsys):
    """--status: a seed counts when its run.json says complete (a killed run, complete false,
    and a seed outside the plan do not); the runs left are priced at the pilot's CPU a run,
    else at the condition's own mean so far, else named as of unknown cost."""
    rules = {"level": 0.95, "seeds": {"paper": [13, 16]}, "claims": [
        _claim("a", "friction-mu0", "friction-mu200", {"kind": "aa", "split": "half", "why": "w"}),
        _claim("b", "tumour-mu0")]}
    (tmp_path / "r.json").write_text(json.dumps(rules))
    out = tmp_path / "runs"
    def record(ensemble_, seed, complete, cpu):
        folder = out / ensemble_ / f"seed-{seed}"
        folder.mkdir(parents=True)
        (folder / "run.json").write_text(json.dumps({"complete": complete, "cpu_s": cpu}))
    record("friction-paper-mu0", 13, True, 1000)
    record("friction-paper-mu0", 14, True, 1400)
    record("friction-paper-mu0", 15, False, 300)     # killed mid-run: not complete
    record("friction-paper-mu0", 12, True, 900)      # a pilot seed: not the plan's
    record("friction-paper-mu200", 13, True, 1800)
    pilot = tmp_path / "pilot.csv"
    pilot.write_text("ensemble,seed,living,cpu_s\nfriction-paper-mu200,7,5,3600\n")
    runs = registered.commands(registered.verdicts.load_rules(tmp_path / "r.json"), "paper", out, 2)
    rows, done, planned, spent, left, unpriced = registered.status(
        runs, "paper", out, {"friction-paper-mu200": 3600.0})
    assert dict((r[0], r[1:]) for r in rows) == {
        "friction-mu0": (2, 4, 2400, 2 * 1200), "friction-mu200": (1, 4, 1800, 3 * 3600),
        "tumour-mu0": (0, 4, 0, None)}
    assert (done, planned, spent, left, unpriced) == (3, 12, 4200, 2400 + 10800, ["tumour-mu0"])
    assert registered.main(["--rules", str(tmp_path / "r.json"), "--size", "paper", "--out", str(out),
                            "--pilot", str(pilot), "--status"]) == 0
    text = capsys.readouterr().out
    assert "friction-mu0: 2 of 4 seeds complete, 0.67 CPU h, about 0.67 CPU h left" in text
    assert ("# in all: 3 of 12 runs complete, 1.2 CPU h spent, about 3.7 CPU h left (1.8 h on 2 cores) "
            "and the runs of tumour-mu0 (no cost known)") in text


def test_a_registration_whose_rule_was_not_applied_is_refused(tmp_path):
    """rules-paper.json before design_check --register: its claims have no seeds of their own,
    and the base's (rules-v2's tumour claims: 13-48) must not be run in their place."""
    (tmp_path / "base.json").write_text(json.dumps({"level": 0.95, "seeds": {"paper": [13, 20]}, "claims": [
        {**_claim("t", "tumour-mu0"), "last_seed": 48}]}))
    (tmp_path / "reg.json").write_text(json.dumps({"extends": "base.json", "seed_rule": {"first": 13}}))
    rules = registered.verdicts.load_rules(tmp_path / "reg.json")
    with pytest.raises(SystemExit, match="apply the registration's seed_rule first"):
        registered.plan(rules, "paper")


def test_the_presets_runs_follow_the_claims_with_frames_at_the_default_s_times(tmp_path, capsys):
    """--presets: each pair's preset at the presets' seeds, after the claims' conditions, its
    frame interval the rules' over the preset's time-step factor (7000 -> 3500 fast, 1750
    faster); a default that no claim runs at those seeds is added; the CPU of two pilots."""
    rules = {"level": 0.95, "runs": {"paper": {"var": {"every": 7000}}}, "claims": [
        _claim("a", "friction-mu0", "friction-mu200", seeds=[13, 22])]}
    presets = {"level": 0.9, "pairing": "seed", "seeds": {"paper": [13, 22]},
               "pairs": [{"scene": "friction", "mu": "0", "preset": "faster"},
                         {"scene": "tumour", "mu": "200", "preset": "fast"}], "measures": []}
    plan = registered.plan(rules, "paper")
    more = registered.preset_plan(presets, "paper", plan)
    assert more == {"friction-mu0-faster": (13, 22), "tumour-mu200": (13, 22), "tumour-mu200-fast": (13, 22)}
    (tmp_path / "r.json").write_text(json.dumps(rules))
    (tmp_path / "p.json").write_text(json.dumps(presets))
    pilots = [tmp_path / "a.csv", tmp_path / "b.csv"]
    pilots[0].write_text("ensemble,seed,living,cpu_s\nfriction-paper-mu0,1,5,1200\n")
    pilots[1].write_text("ensemble,seed,living,cpu_s\nfriction-paper-mu0-faster,1,5,300\n")
    assert registered.main(["--rules", str(tmp_path / "r.json"), "--size", "paper", "--out", "/x",
                            "--presets", str(tmp_path / "p.json"), "--pilot", str(pilots[0]),
                            "--pilot", str(pilots[1])]) == 0
    out = capsys.readouterr().out
    names = [ln.split(":")[0][2:] for ln in out.splitlines() if ln.startswith("# ") and "seeds" in ln]
    assert names == ["friction-mu0", "friction-mu200", "friction-mu0-faster", "tumour-mu200", "tumour-mu200-fast"]
    assert ("ensemble.py friction --size paper --mu 0 --fidelity faster --first-seed 13 --seeds 10 --jobs 2 "
            "--var every 1750 --out /x/friction-paper-mu0-faster") in out
    assert "--fidelity fast --first-seed 13 --seeds 10 --jobs 2 --var every 3500 --out /x/tumour-paper-mu200-fast" in out
    assert "ensemble.py tumour --size paper --mu 200 --first-seed 13 --seeds 10 --jobs 2 --var every 7000" in out
    assert "# friction-mu0-faster: seeds 13-22 (10 runs), 0.83 CPU h" in out
    # an interval the factor does not divide would put the frames off the default's times
    with pytest.raises(SystemExit, match="not a multiple"):
        registered.frame_variables({"every": 7001}, "friction-mu0-faster")


def test_done_runs_are_left_out_of_the_plan_and_counted_complete(tmp_path, capsys):
    """--done: a seed with a row in a committed measures CSV (or its stopped CSV) is not run
    again, even when --out no longer holds its folder (a new machine), and --status counts it
    complete at the CSV's cpu_s; the seeds left run as spans of consecutive seeds."""
    rules = {"level": 0.95, "seeds": {"paper": [13, 18]}, "claims": [
        _claim("a", "friction-mu0", "friction-mu200", {"kind": "aa", "split": "half", "why": "w"})]}
    (tmp_path / "r.json").write_text(json.dumps(rules))
    done = tmp_path / "paper.csv"
    done.write_text("ensemble,seed,living,cpu_s\nfriction-paper-mu0,13,5,600\nfriction-paper-mu0,14,5,1200\n"
                    "friction-paper-mu0,16,5,900\nfriction-paper-mu0,7,5,100\n")   # 7: not the plan's
    stopped = tmp_path / "paper-stopped.csv"
    stopped.write_text("ensemble,seed,step,error\nfriction-paper-mu200,18,4530,bond too long\n")
    base = ["--rules", str(tmp_path / "r.json"), "--size", "paper", "--out", str(tmp_path / "none"),
            "--done", str(done), "--done", str(stopped)]
    assert registered.main([*base, "--per-seed"]) == 0
    lines = capsys.readouterr().out.splitlines()
    got = [(x.split("--out ")[1].rsplit("/", 1)[1], int(x.split("--first-seed ")[1].split()[0])) for x in lines]
    assert got == [("friction-paper-mu0", s) for s in (15, 17, 18)] + [("friction-paper-mu200", s)
                                                                      for s in (13, 14, 15, 16, 17)]
    runs = registered.commands(registered.verdicts.load_rules(tmp_path / "r.json"), "paper", "/x", 2,
                               done=registered.read_done([done, stopped]))
    assert [(c, lo, hi) for c, lo, hi, _ in runs] == [("friction-mu0", 15, 15), ("friction-mu0", 17, 18),
                                                      ("friction-mu200", 13, 17)]
    assert registered.main(base) == 0                # the plan: a condition resumed at scattered seeds
    plan = capsys.readouterr().out                   # is one command per span, named once in the total
    assert "# friction-mu0: seed 15 (1 run), no pilot" in plan and "# friction-mu0: seeds 17-18 (2 runs)" in plan
    assert "# in all: 0.0 CPU h and the runs of friction-mu0, friction-mu200 (no pilot)" in plan
    assert registered.main([*base, "--status"]) == 0
    text = capsys.readouterr().out
    assert "friction-mu0: 3 of 6 seeds complete, 0.75 CPU h, about 0.75 CPU h left" in text
    assert "# in all: 4 of 12 runs complete" in text
    wrong = tmp_path / "w.csv"
    wrong.write_text("a,b\n1,2\n")
    with pytest.raises(SystemExit, match="--done .*w.csv: not a measures CSV"):
        registered.read_done([wrong])


def test_run_measures_each_seed_as_it_completes_and_reports_the_failed(tmp_path, monkeypatch):
    """--run: one seed a job in the plan's order; with --measure each seed is measured and merged
    into the CSV (measures.py --update --seed) after its run, one merge at a time; a seed whose run
    fails is named, and the exit status says so."""
    calls, active, most = [], [0], [0]
    import threading
    import time
    lock = threading.Lock()

    class Done:
        def __init__(self, code):
            self.returncode = code

    def fake_run(cmd, cwd=None, check=False):
        if "measures.py" in cmd[1]:
            with lock:
                active[0] += 1
                most[0] = max(most[0], active[0])
            calls.append(("measure", cmd[2], cmd[cmd.index("--seed") + 1], cmd[cmd.index("-o") + 1],
                          "--update" in cmd))
            time.sleep(0.05)        # long enough for a second merge to overlap, were they not serial
            with lock:
                active[0] -= 1
            return Done(0)
        seed = int(cmd[cmd.index("--first-seed") + 1])
        calls.append(("run", seed))
        return Done(1 if seed == 14 else 0)
    monkeypatch.setattr(registered.subprocess, "run", fake_run)
    runs = [("friction-mu0", s, s, ["/usr/bin/python3", "tools/report/ensemble.py", "friction", "--first-seed",
                                    str(s), "--out", "/x/friction-paper-mu0"]) for s in (13, 14, 15)]
    failed = registered.run_seeds(runs, 2, measure="/c/paper.csv")
    assert failed == ["friction-mu0 seed 14"]
    assert sorted(c[1] for c in calls if c[0] == "run") == [13, 14, 15]
    # each seed's own run measured, and only it (--seed): the folder's others are not measured again
    assert sorted(c for c in calls if c[0] == "measure") == [
        ("measure", "/x/friction-paper-mu0", str(s), "/c/paper.csv", True) for s in (13, 14, 15)]
    assert most[0] == 1
    with pytest.raises(SystemExit):
        registered.main(["--rules", "x", "--size", "paper", "--measure", "m.csv"])   # no --run


def test_condition_keeps_those_conditions_in_the_order_given(tmp_path):
    rules = {"level": 0.95, "seeds": {"paper": [13, 14]}, "claims": [
        _claim("a", "friction-mu0", "friction-mu200", {"kind": "aa", "split": "half", "why": "w"}),
        _claim("b", "tumour-mu0")]}
    (tmp_path / "r.json").write_text(json.dumps(rules))
    rules = registered.verdicts.load_rules(tmp_path / "r.json")
    runs = registered.commands(rules, "paper", "/x", 1, per_seed=True, only=["tumour-mu0", "friction-mu200"])
    assert [(c, lo) for c, lo, _, _ in runs] == [("tumour-mu0", 13), ("tumour-mu0", 14),
                                                 ("friction-mu200", 13), ("friction-mu200", 14)]
    with pytest.raises(SystemExit, match="--condition tumour-mu9: not a condition of the plan"):
        registered.commands(rules, "paper", "/x", 1, only=["tumour-mu9"])

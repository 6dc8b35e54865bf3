#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The runs a rules file registers at one size, read from the file itself (no seed typed in a
command): per condition, the seeds its claims are decided on, and the ensemble.py command that
runs them. Prints the plan, and with --run runs it, a seed a job, the conditions with the most
claims first (a claim is decided only on all of its seeds, so finishing one condition's
seeds before starting the next decides claims sooner). Resumable: ensemble.py skips a seed
whose run is complete, and --done a seed already measured.

    PYTHONPATH=tools /usr/bin/python3 tools/report/registered.py \\
        --rules examples/verdicts/rules-paper.json --size paper \\
        [--out /tmp/epicell-ensembles/paper] [--pilot examples/verdicts/paper-pilot.csv] [--run] [--jobs 2]
        [--per-seed]    # one command a seed, for workers that share a queue
        [--status]      # how far the plan is in --out: complete seeds, CPU spent and left
        [--presets examples/verdicts/presets-paper.json]   # and the presets' runs after them
        [--done examples/verdicts/paper.csv --done examples/verdicts/paper-stopped.csv]
                        # runs measured already (committed): not run again, counted as done
        [--measure examples/verdicts/paper.csv --measure-stopped examples/verdicts/paper-stopped.csv]
                        # with --run: each seed measured into the CSV as it completes

A condition's name says how it is run: SCENE-muMU, then optional parts: 'soft' or 'stiff'
(the one-type tissue, --tissue soft / stiff), 'streamK' (--stream K: the seeds' twins, their placements
with another division stream), 'fast' / 'faster' (--fidelity), KEYVALUE (--set KEY VALUE,
KEY a cell value of the parameter file, matched without regard to case: adiv200 -> --set Adiv
200). The scene variables every run takes (the frame interval) are the registration's
"runs": {SIZE: {"var": {NAME: VALUE}}}. With --pilot (one or more), the plan adds the CPU
time each condition will take at the pilot's mean per run.

The run folders live outside the repository (--out) and may be lost; the measures are
committed. --done names measures CSVs (measures.py's -o and --stopped files): a seed with a
row there is done, whatever --out holds, so a plan resumes on a new machine from what was
committed. --run runs one seed per job, --jobs at once, in the plan's order; with --measure
each seed's measures are merged into that CSV (measures.py --update --seed) as soon as it
completes, so what a stop leaves behind is one commit away from being kept.

With --presets, a presets rules file's runs follow the claims': per pair, the preset's
condition (SCENE-muMU-PRESET) at the presets' registered seeds, its frame interval the
rules' divided by the preset's time-step factor (examples/common/tissue.lmp: 2 for fast, 4
for faster), so that its frames fall at the default's times. The defaults they are compared
with are conditions of the claims already, or are added at the presets' seeds.
"""
import argparse
import concurrent.futures
import csv
import json
import re
import shlex
import subprocess
import sys
import threading
from pathlib import Path

from epicell2d import verdicts

ROOT = Path(__file__).resolve().parents[2]
PARAMS = ROOT / "potentials" / "epicell2d.params"
FIDELITIES = ("fast", "faster")
# the presets' time steps over the default's (examples/common/tissue.lmp: dt 0.005, 0.01, 0.02 us)
DT_FACTOR = {"fast": 2, "faster": 4}


def cell_keys(params=PARAMS):
    """The cell values of the parameter file (`cell TYPE KEY VALUE` lines)."""
    keys = set()
    for line in Path(params).read_text().splitlines():
        words = line.split("#")[0].split()
        if len(words) == 4 and words[0] == "cell":
            keys.add(words[2])
    return keys


def ensemble_args(condition, size, params=PARAMS):
    """The ensemble.py arguments (scene first) that run `condition` at `size`."""
    scene, *parts = condition.split("-")
    args = [scene, "--size", size]
    keys = {k.lower(): k for k in cell_keys(params)}
    for part in parts:
        mu = re.fullmatch(r"mu([0-9.]+)", part)
        stream = re.fullmatch(r"stream([0-9]+)", part)
        kv = re.fullmatch(r"([a-z]+)([0-9.]+)", part)
        if mu:
            args += ["--mu", mu.group(1)]
        elif stream:
            args += ["--stream", stream.group(1)]
        elif part in ("soft", "stiff"):
            args += ["--tissue", part]
        elif part in FIDELITIES:
            args += ["--fidelity", part]
        elif kv and kv.group(1) in keys:
            args += ["--set", keys[kv.group(1)], kv.group(2)]
        else:
            raise SystemExit(f"registered: condition {condition}: {part!r} is neither muMU, soft, stiff, streamK, "
                             f"{' nor '.join(FIDELITIES)}, nor a cell value of {params.name} with a number")
    return args


def plan(rules, size):
    """{condition: (first, last)}: the seeds each condition runs, the span of every claim on
    it (its condition, reference and control condition), in the order to run them."""
    spans, claims = {}, {}
    for claim in rules["claims"]:
        if "seed_rule" in rules and size not in claim.get("seeds", {}):
            # a registration whose rule has not been applied: the base's seeds would run
            raise SystemExit(f"registered: claim {claim['id']} has no seeds of its own at the {size} "
                             "size: apply the registration's seed_rule first (design_check.py --register)")
        first, last = verdicts.registered_seeds(claim, rules, size)
        if last is None:
            raise SystemExit(f"registered: claim {claim['id']}: no registered seeds at the {size} size")
        control = claim["control"]
        for cond in (claim["condition"], claim.get("reference"),
                     control.get("condition") if control["kind"] in verdicts.CONDITION_CONTROLS else None):
            if cond:
                lo, hi = spans.get(cond, (first, last))
                spans[cond] = (min(lo, first), max(hi, last))
                claims[cond] = claims.get(cond, 0) + 1
    return dict(sorted(spans.items(), key=lambda kv: (-claims[kv[0]], kv[0])))


def preset_plan(presets, size, claims_plan):
    """{condition: (first, last)} of a presets rules file (presets-paper.json): each pair's
    preset at the presets' registered seeds at `size`, and its default where `claims_plan`
    does not run those seeds already."""
    first, last = verdicts.preset_span(presets, size)
    if last is None:
        raise SystemExit(f"registered: the presets file registers no seeds at the {size} size "
                         f"(\"seeds\": {{\"{size}\": [first, last]}})")
    out = {}
    for pair in presets["pairs"]:
        if pair["preset"] not in DT_FACTOR:
            raise SystemExit(f"registered: presets pair {pair}: preset {pair['preset']!r} is not "
                             f"{' or '.join(DT_FACTOR)}")
        default = f"{pair['scene']}-mu{pair['mu']}"
        lo, hi = claims_plan.get(default, (first, first - 1))
        if default not in claims_plan or lo > first or hi < last:
            out[default] = (min(lo, first), max(hi, last))
        out[f"{default}-{pair['preset']}"] = (first, last)
    return out


def frame_variables(variables, cond):
    """The scene variables of a condition's runs: a preset's frame interval ("every") divided
    by its time-step factor, so that its frames fall at the default's times."""
    preset = next((p for p in cond.split("-") if p in DT_FACTOR), None)
    if preset is None or "every" not in variables:
        return variables
    every = int(variables["every"])
    if every % DT_FACTOR[preset]:
        raise SystemExit(f"registered: condition {cond}: the frame interval {every} is not a multiple "
                         f"of the {preset} preset's time-step factor {DT_FACTOR[preset]}")
    return {**variables, "every": every // DT_FACTOR[preset]}


def read_done(paths):
    """{(ensemble, seed): CPU s or None}: the runs with a row in the measures CSVs `paths`
    (measures.py's -o files, whose cpu_s they keep, and its --stopped files)."""
    done = {}
    for path in paths:
        with open(path) as f:
            for row in csv.DictReader(f):
                if "ensemble" not in row or "seed" not in row:
                    raise SystemExit(f"registered: --done {path}: not a measures CSV (no ensemble and "
                                     "seed columns); give measures.py's -o or --stopped file")
                cpu = row.get("cpu_s")
                done[(row["ensemble"], int(row["seed"]))] = float(cpu) if cpu not in (None, "") else None
    return done


def commands(rules, size, out, jobs, per_seed=False, presets=None, done=None, only=None):
    """(condition, first, last, ensemble.py command) per condition, or with `per_seed` one
    command per seed (first == last; one job each), for workers that share a queue. With
    `presets` (a presets rules file) the presets' runs come after the claims'. The seeds of
    `done` (read_done()) are left out: a condition then runs the spans of the seeds left.
    `only` (condition names) keeps those conditions of the plan, in that order."""
    variables = rules.get("runs", {}).get(size, {}).get("var", {})
    lines = []
    conditions = plan(rules, size)
    if presets:
        conditions = {**conditions, **preset_plan(presets, size, conditions)}
    if only:
        unknown = [c for c in only if c not in conditions]
        if unknown:
            raise SystemExit(f"registered: --condition {', '.join(unknown)}: not a condition of the plan "
                             f"(it has {', '.join(conditions)})")
        conditions = {c: conditions[c] for c in only}
    for cond, (first, last) in conditions.items():
        e = verdicts.ensemble_name(cond, size)
        left = [s for s in range(first, last + 1) if (e, s) not in (done or {})]
        for lo, hi in ([(s, s) for s in left] if per_seed else verdicts.seed_spans(left)):
            cmd = ["/usr/bin/python3", "tools/report/ensemble.py", *ensemble_args(cond, size),
                   "--first-seed", str(lo), "--seeds", str(hi - lo + 1), "--jobs", str(1 if per_seed else jobs)]
            for name, value in frame_variables(variables, cond).items():
                cmd += ["--var", name, str(value)]
            cmd += ["--out", str(Path(out) / verdicts.ensemble_name(cond, size))]
            lines.append((cond, lo, hi, cmd))
    return lines


def status(runs, size, out, cpu=None, done=None):
    """How far the plan (commands()' rows, one per condition) is: per condition (complete
    seeds of the planned ones, the CPU they took, the runs left), from `done` (read_done():
    the measured runs, their CPU from the CSV) and else each seed's run.json in `out` as
    ensemble.py writes it. `cpu` {ensemble: CPU s a run} prices the runs left (else the
    condition's own mean so far). Returns (rows, done, planned, spent_s, left_s, unpriced
    conditions)."""
    rows, done_all, planned, spent, left, unpriced = [], 0, 0, 0.0, 0.0, []
    for cond, first, last, _ in runs:
        e = verdicts.ensemble_name(cond, size)
        seeds = range(first, last + 1)
        records = []
        for seed in seeds:
            path = Path(out) / e / f"seed-{seed}" / "run.json"
            if (e, seed) in (done or {}):
                record = {"complete": True, "cpu_s": done[(e, seed)] or 0.0}
            else:
                record = json.loads(path.read_text()) if path.exists() else {}
            if record.get("complete"):
                records.append(record)
        cost = sum(r["cpu_s"] for r in records)
        per_run = (cpu or {}).get(e, cost / len(records) if records else None)
        rest = len(seeds) - len(records)
        rest_s = None if per_run is None else rest * per_run
        if rest and rest_s is None:
            unpriced.append(cond)
        rows.append((cond, len(records), len(seeds), cost, rest_s))
        done_all, planned, spent, left = (done_all + len(records), planned + len(seeds), spent + cost,
                                          left + (rest_s or 0.0))
    return rows, done_all, planned, spent, left, unpriced


def run_seeds(runs, jobs, measure=None, measure_stopped=None):
    """Run the per-seed commands `runs` (commands(per_seed=True)), `jobs` at once in their
    order; with `measure`, measure each seed alone and merge it into that measures CSV
    (measures.py --seed --update, a stopped run into `measure_stopped`) as soon as it ends,
    one merge at a time. Returns the conditions with a seed that did not complete."""
    lock, failed = threading.Lock(), []

    def one(run):
        cond, seed, _, cmd = run
        ok = subprocess.run(cmd, cwd=ROOT).returncode == 0
        if measure:
            folder = cmd[cmd.index("--out") + 1]
            merge = ["/usr/bin/python3", "tools/report/measures.py", folder, "--seed", str(seed),
                     "-o", str(measure), "--update",
                     *(["--stopped", str(measure_stopped)] if measure_stopped else [])]
            with lock:
                subprocess.run(merge, cwd=ROOT, check=True)
        return cond, seed, ok

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for cond, seed, ok in pool.map(one, runs):
            if not ok:
                failed.append(f"{cond} seed {seed}")
    return failed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rules", required=True)
    ap.add_argument("--size", choices=("quick", "paper"), required=True)
    ap.add_argument("--out", default="/tmp/epicell-ensembles/registered")
    ap.add_argument("--pilot", action="append", default=[], help="a measures CSV whose cpu_s "
                    "gives each condition's cost (may be given more than once)")
    ap.add_argument("--presets", help="a presets rules file whose runs follow the claims' (presets-paper.json)")
    ap.add_argument("--done", action="append", default=[], help="a measures CSV (measures.py -o or "
                    "--stopped) whose runs are done: not run again, counted complete by --status "
                    "(may be given more than once)")
    ap.add_argument("--measure", help="with --run: merge each seed's measures into this CSV as it "
                    "completes (measures.py --seed S --update)")
    ap.add_argument("--measure-stopped", help="with --measure: and the runs that stopped into this CSV")
    ap.add_argument("--condition", action="append", default=[], help="only this condition of the "
                    "plan (may be given more than once: run in the order given)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--run", action="store_true", help="run the plan, one seed a job, --jobs at once "
                    "(else print it)")
    ap.add_argument("--status", action="store_true", help="how far the plan is in --out: per "
                    "condition the complete seeds, the CPU they took and (at --pilot's cost, else "
                    "their own) the CPU left")
    ap.add_argument("--per-seed", action="store_true", help="print one command per seed, one job "
                    "each (for workers that share a queue), without the comments")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error(f"--jobs {args.jobs}: give at least 1 (the runs at once)")
    if (args.measure or args.measure_stopped) and not args.run:
        ap.error("--measure and --measure-stopped merge the runs of --run: give --run, or measure the "
                 "folders with tools/report/measures.py")
    if args.measure_stopped and not args.measure:
        ap.error("--measure-stopped goes with --measure (the CSV of the complete runs)")
    rules = verdicts.load_rules(args.rules)
    presets = verdicts.load_rules(args.presets) if args.presets else None
    done = read_done(args.done)
    cpu = {}
    for pilot in args.pilot:
        table, _ = verdicts.read_measures(pilot)
        cpu.update({e: sum(m["cpu_s"]) / len(m["cpu_s"]) for e, m in table.items() if m.get("cpu_s")})
    if args.per_seed:
        if args.run:
            raise SystemExit("registered: --per-seed prints the commands for a queue; --run runs them itself")
        for *_, cmd in commands(rules, args.size, args.out, 1, per_seed=True, presets=presets, done=done,
                                only=args.condition):
            print(shlex.join(cmd))
        return 0
    total, unknown = 0.0, []
    runs = commands(rules, args.size, args.out, args.jobs, presets=presets, only=args.condition)
    if args.status:
        rows, n_done, planned, spent, left, unpriced = status(runs, args.size, args.out, cpu, done)
        for cond, k, n, cost, rest in rows:
            print(f"{cond}: {k} of {n} seeds complete, {cost / 3600:.2f} CPU h" +
                  (f", about {rest / 3600:.2f} CPU h left" if rest else ""))
        print(f"# in all: {n_done} of {planned} runs complete, {spent / 3600:.1f} CPU h spent, about "
              f"{left / 3600:.1f} CPU h left ({left / 3600 / args.jobs:.1f} h on {args.jobs} cores)" +
              (f" and the runs of {', '.join(unpriced)} (no cost known)" if unpriced else ""))
        return 0
    left = commands(rules, args.size, args.out, args.jobs, presets=presets, done=done, only=args.condition)
    for cond, first, last, cmd in left:
        e = verdicts.ensemble_name(cond, args.size)
        n = last - first + 1
        cost = f"{n * cpu[e] / 3600:.2f} CPU h at the pilot's {cpu[e] / 60:.1f} min a run" if e in cpu else "no pilot"
        if e in cpu:
            total += n * cpu[e] / 3600
        elif cond not in unknown:  # a condition resumed at scattered seeds comes as several commands
            unknown.append(cond)
        print(f"# {cond}: {verdicts.seeds_text(range(first, last + 1))} ({n} run{'s' * (n > 1)}), {cost}")
        print(shlex.join(cmd))
    print(f"# in all: {total:.1f} CPU h" + (f" and the runs of {', '.join(unknown)} (no pilot)" if unknown else "")
          + (f"; {len(done)} runs done already (--done)" if done else ""))
    if not args.run:
        return 0
    seeds = commands(rules, args.size, args.out, 1, per_seed=True, presets=presets, done=done, only=args.condition)
    failed = run_seeds(seeds, args.jobs, args.measure, args.measure_stopped)
    if failed:
        print(f"registered: {', '.join(failed)} did not complete (their folders' run.json say why)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

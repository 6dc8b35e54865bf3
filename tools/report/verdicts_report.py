#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The paper's claims decided over seeds: the rules of examples/verdicts/rules.json applied
to the per-seed measures of a CSV of tools/report/measures.py. Writes a machine-readable
summary (per claim: the seeds, the effect with its interval, the threshold, the verdict,
the control's verdict, the data file) and a page for people:

    PYTHONPATH=tools /usr/bin/python3 tools/report/verdicts_report.py --size quick \\
        [--rules examples/verdicts/rules.json] [--data examples/verdicts/quick.csv] \\
        [--json examples/verdicts/quick.json] [--page examples/verdicts/VERDICTS-quick.md]

A rule's condition "SCENE-muMU" is the ensemble SCENE-SIZE-muMU of the CSV. Every number in
both outputs is computed here from the CSV; nothing is typed in.
"""
import argparse
import csv
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

from epicell2d import verdicts

ROOT = Path(__file__).resolve().parents[2]


def ensemble_name(condition, size):
    scene, _, rest = condition.partition("-")
    return f"{scene}-{size}" + (f"-{rest}" if rest else "")


def read_measures(path):
    """{ensemble: {measure: [value per seed, in seed order]}}, and the seeds."""
    table = defaultdict(lambda: defaultdict(list))
    seeds = defaultdict(list)
    with open(path) as f:
        rows = sorted(csv.DictReader(f), key=lambda r: (r["ensemble"], int(r["seed"])))
    for r in rows:
        seeds[r["ensemble"]].append(int(r["seed"]))
        for k, v in r.items():
            if k not in ("ensemble", "seed"):
                table[r["ensemble"]][k].append(float(v))
    return table, seeds


def judge(claim, table, seeds, size, level):
    """One claim's entry of the summary."""
    cond = ensemble_name(claim["condition"], size)
    ref = ensemble_name(claim["reference"], size) if claim.get("reference") else None
    missing = [e for e in (cond, ref) if e and e not in table]
    entry = {"id": claim["id"], "paper": claim["paper"], "measure": claim["measure"],
             "condition": cond, "reference": ref, "effect_kind": claim["effect"]}
    if missing:
        entry.update(verdict="not run", why=f"no seeds of {', '.join(missing)} in the data")
        return entry
    wanted = [claim["measure"]] + ([claim["control"]["measure"]]
                                   if claim["control"]["kind"] == "measure" else [])
    absent = [m for m in wanted if not table[cond].get(m)]
    if absent:
        entry.update(verdict="not measured", why=f"the data have no {', '.join(absent)} of {cond}")
        return entry
    values = table[cond][claim["measure"]]
    reference = table[ref][claim["measure"]] if ref else None
    control = claim["control"]
    if control["kind"] == "swapped":
        c_values, c_ref = reference, values
    elif control["kind"] == "measure":
        c_values, c_ref = table[cond][control["measure"]], None
    else:
        raise SystemExit(f"verdicts_report: claim {claim['id']}: unknown control kind {control['kind']!r}")
    finite = all(math.isfinite(v) for v in values + (reference or []) + c_values + (c_ref or []))
    if not finite:
        entry.update(verdict="not measured", why="a seed has no value of the measure (no such cells)")
        return entry
    out = verdicts.decide(values, claim["threshold"], claim["side"], control=c_values,
                          reference=reference, control_reference=c_ref, level=level,
                          relative=claim["effect"] == "relative")
    entry.update(out)
    entry["seeds_of"] = {cond: seeds[cond], **({ref: seeds[ref]} if ref else {})}
    entry["control"]["kind"] = control["kind"]
    entry["control"]["why"] = control["why"]
    if control["kind"] == "measure":
        entry["control"]["measure"] = control["measure"]
    return entry


def plain(x):
    """The summary as strict JSON: an infinite number of seeds needed is null."""
    if isinstance(x, dict):
        return {k: plain(v) for k, v in x.items()}
    if isinstance(x, list):
        return [plain(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def fmt(x):
    if isinstance(x, float) and math.isinf(x):
        return "more than 1000"
    return f"{x:.3g}" if isinstance(x, float) else str(x)


def page(summary, size):
    lines = [f"# The paper's claims over seeds ({size} size)", "",
             f"Written by `tools/report/verdicts_report.py --size {size}` from `{summary['data']}` "
             f"(one row per run: `tools/report/measures.py` on the ensembles of "
             f"`tools/report/ensemble.py`) under the rules of `{summary['rules']}`, fixed before "
             "the runs. Each effect has its 95% interval over the seeds; a claim is reproduced "
             "when the interval lies wholly on the paper's side of the threshold. A claim counts "
             "as decided only when its control, a case where it must fail, comes out not "
             "reproduced.", "",
             "| claim (the paper) | measure, effect | seeds | effect [95% interval] | threshold "
             "| verdict | control | control's verdict |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for c in summary["claims"]:
        if "lo" not in c:
            lines.append(f"| {c['paper']} | {c['measure']} | - | - | - | {c['verdict']}: {c['why']} | - | - |")
            continue
        effect = "relative difference" if c["effect_kind"] == "relative" else "value"
        rel = f" of {c['condition']} against {c['reference']}" if c.get("reference") else f" in {c['condition']}"
        needed = c.get("seeds_needed")
        verdict = c["verdict"] + ((f" (about {needed} seeds would decide it)" if needed is not None
                                   and math.isfinite(needed) else " (the effect sits on the "
                                   "threshold: more than 1000 seeds would be needed)")
                                  if c["verdict"] == "inconclusive" else "")
        ctl = c["control"]
        ok = "" if c["control_ok"] else " (so the claim's test does not decide)"
        lines.append(f"| {c['paper']} | {c['measure']}, {effect}{rel} | {c['seeds']} | "
                     f"{fmt(c['effect'])} [{fmt(c['lo'])}, {fmt(c['hi'])}] | {c['side']} "
                     f"{fmt(c['threshold'])} | {verdict} | {ctl['why']} | {ctl['verdict']} "
                     f"{fmt(ctl['effect'])} [{fmt(ctl['lo'])}, {fmt(ctl['hi'])}]{ok} |")
    decided = [c for c in summary["claims"] if c.get("control_ok")]
    lines += ["", f"Decided by a test that failed its control: {len(decided)} of "
              f"{len(summary['claims'])} claims; of those reproduced: "
              f"{sum(c['verdict'] == 'reproduced' for c in decided)}. CPU time of the runs: "
              f"{summary['cpu_s'] / 60:.1f} min.", ""]
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", choices=("quick", "paper"), default="quick")
    ap.add_argument("--rules", default=str(ROOT / "examples" / "verdicts" / "rules.json"))
    ap.add_argument("--data")
    ap.add_argument("--json")
    ap.add_argument("--page")
    args = ap.parse_args(argv)
    folder = ROOT / "examples" / "verdicts"
    data = Path(args.data or folder / f"{args.size}.csv")
    rules = json.loads(Path(args.rules).read_text())
    table, seeds = read_measures(data)
    rel = lambda p: str(Path(p).resolve().relative_to(ROOT)) if Path(p).resolve().is_relative_to(ROOT) else str(p)
    summary = {"size": args.size, "rules": rel(args.rules), "data": rel(data),
               "level": rules["level"],
               "cpu_s": sum(sum(m["cpu_s"]) for m in table.values()),
               "claims": [judge(c, table, seeds, args.size, rules["level"]) for c in rules["claims"]]}
    out_json = Path(args.json or folder / f"{args.size}.json")
    out_json.write_text(json.dumps(plain(summary), indent=1, allow_nan=False) + "\n")
    out_page = Path(args.page or folder / f"VERDICTS-{args.size}.md")
    out_page.write_text(page(summary, args.size))
    for c in summary["claims"]:
        print(f"{c['id']}: {c['verdict']}" + (f" (control: {c['control']['verdict']})" if "control" in c else ""))
    print(f"verdicts_report: wrote {out_json} and {out_page}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Are the cheaper presets equivalent to the default? The rules of
examples/verdicts/presets.json (margins fixed before the runs) applied to the per-seed
measures of a CSV of tools/report/measures.py:

    PYTHONPATH=tools /usr/bin/python3 tools/report/presets_report.py --size quick \\
        [--rules examples/verdicts/presets.json] [--data examples/verdicts/quick.csv] \\
        [--json examples/verdicts/presets-quick.json] [--page examples/verdicts/PRESETS-quick.md] \\
        [--stopped STOPPED.csv]

Per scene, friction and measure: the preset's seeds against the default's (ensembles
SCENE-SIZE-muMU-PRESET and SCENE-SIZE-muMU), the difference with its 90% interval, and
the verdict of epicell2d.verdicts.equivalence. With "last_seed" in the rules the seeds
first_seed..last_seed are registered (at one size, "seeds": {SIZE: [first, last]}, which a
registration that extends the rules sets): a pair that lacks one of them is "not run", naming the
runs that stopped (measures.py --stopped) when given. Beside it the same test on a known
difference, the friction's own (SCENE-SIZE-mu0 against SCENE-SIZE-mu200): where the friction
moves a measure by more than the margin, the test must say "not equivalent" there, or it
has not the power to call the preset equivalent. Every number is computed from the CSV.
"""
import json
import math
import sys
from pathlib import Path

from epicell2d import verdicts

ROOT = Path(__file__).resolve().parents[2]


def missing(seeds, ensembles, first, last, stopped):
    """With registered seeds first..last: "not run" and why, when an ensemble lacks one of
    them (naming the runs that stopped, and their errors); else None."""
    if last is None:
        return None
    registered = set(range(first, int(last) + 1))
    gaps = []
    for e in ensembles:
        lacking = sorted(registered - set(seeds.get(e, [])))
        absent = [s for s in lacking if (e, s) not in stopped]
        for s in lacking:
            if (e, s) in stopped:
                gaps.append(f"{e} seed {s} stopped at step {stopped[e, s]['step']}: {stopped[e, s]['error']}")
        if absent:
            gaps.append(f"{e} {verdicts.seeds_text(absent)} not in the data")
    if not gaps:
        return None
    return {"verdict": "not run", "why": f"the registered seeds {first}-{last} are decided all at "
            "once or not at all; missing: " + "; ".join(gaps)}


def compare(table, seeds, a, b, rule, first, level, last=None, paired=False):
    """One measure of ensemble a against ensemble b from seed `first` on (to `last`); None
    when either lacks 2 seeds or a value. `paired`: seed by seed, on the seeds both have."""
    if a not in table or b not in table:
        return None
    va, sa = verdicts.seeds_from(table, seeds, a, first, last)
    vb, sb = verdicts.seeds_from(table, seeds, b, first, last)
    m = rule["measure"]
    xa, xb = va.get(m, []), vb.get(m, [])
    if paired:
        common = sorted(set(sa) & set(sb))
        xa = [xa[sa.index(sd)] for sd in common] if m in va else []
        xb = [xb[sb.index(sd)] for sd in common] if m in vb else []
        sa = sb = common
    if len(xa) < 2 or len(xb) < 2 or not all(math.isfinite(x) for x in xa + xb):
        return None
    if rule["effect"] == "relative" and not (sum(xa) > 0 and sum(xb) > 0):
        return None
    out = verdicts.equivalence(xa, xb, rule["margin"], relative=rule["effect"] == "relative", level=level,
                               paired=paired)
    out["pairing"] = "seed" if paired else "independent"
    out["seeds_of"] = {a: sa, b: sb}
    return out


def summarize(rules, table, seeds, size, stopped=None):
    first, last = verdicts.preset_span(rules, size)
    level, stopped = rules["level"], stopped or {}
    paired = rules.get("pairing") == "seed"     # the preset and the default on the same seeds
    out = []
    for pair in rules["pairs"]:
        scene, mu, preset = pair["scene"], pair["mu"], pair["preset"]
        default = f"{scene}-{size}-mu{mu}"
        cheap = f"{default}-{preset}"
        power_a, power_b = f"{scene}-{size}-mu0", f"{scene}-{size}-mu200"
        for rule in rules["measures"]:
            entry = {"scene": scene, "mu": mu, "preset": preset, "measure": rule["measure"],
                     "effect_kind": rule["effect"], "margin": rule["margin"], "why": rule["why"],
                     "preset_ensemble": cheap, "default_ensemble": default}
            test = (missing(seeds, (cheap, default), first, last, stopped)
                    or compare(table, seeds, cheap, default, rule, first, level, last, paired))
            entry["test"] = test if test else {"verdict": "not measured"}
            power = (missing(seeds, (power_a, power_b), first, last, stopped)
                     or compare(table, seeds, power_a, power_b, rule, first, level, last, paired))
            entry["power"] = power if power else {"verdict": "not measured"}
            out.append(entry)
    return out


def fmt(x):
    return f"{x:.3g}"


def shown(t, relative):
    if "lo" not in t:
        return t["verdict"]
    scale, unit = (100.0, "%") if relative else (1.0, "")
    return (f"{t['verdict']}: {fmt(scale * t['effect'])}{unit} [{fmt(scale * t['lo'])}, "
            f"{fmt(scale * t['hi'])}]{unit}, {t['seeds']} seeds")


def page(summary, size):
    lines = [f"# The presets against the default ({size} size)", "",
             f"Written by `tools/report/presets_report.py --size {size}` from `{summary['data']}` "
             f"under the margins of `{summary['rules']}`, fixed before the runs. A preset is "
             "equivalent on a measure when the 90% interval of its difference from the default "
             + ("(paired by seed: the mean of the per-seed differences, the preset and the default "
                "run on the same seeds) " if summary.get("pairing") == "seed" else "(independent seeds) ")
             + "lies inside the margin. The last column applies the same test to "
             "a known difference, the friction's own (the default at mu = 0 against mu = 200): "
             "where it says not equivalent, the test has shown it can flag a bias of that size.", "",
             "| scene, mu, preset | measure | margin | preset against default | mu = 0 against mu = 200 (power) |",
             "| --- | --- | --- | --- | --- |"]
    for e in summary["comparisons"]:
        rel = e["effect_kind"] == "relative"
        margin = f"{fmt(100 * e['margin'])}%" if rel else fmt(e["margin"])
        lines.append(f"| {e['scene']}, {e['mu']}, {e['preset']} | {e['measure']} | +-{margin} | "
                     f"{shown(e['test'], rel)} | {shown(e['power'], rel)} |")
    tally = {}
    for e in summary["comparisons"]:
        key = (e["scene"], e["mu"], e["preset"])
        tally.setdefault(key, dict.fromkeys((*verdicts.EQUIVALENCE, "not measured", "not run"), 0))
        tally[key][e["test"]["verdict"]] += 1
    lines += ["", "Per preset: " + "; ".join(
        f"{s} mu = {m} {p}: " + ", ".join(f"{v} {k}" for k, v in t.items() if v)
        for (s, m, p), t in tally.items()) + ".", ""]
    whys = sorted({e[k]["why"] for e in summary["comparisons"] for k in ("test", "power")
                   if e[k]["verdict"] == "not run"})
    if whys:
        lines += ["Not run (each such row):", "", *[f"- {w}" for w in whys], ""]
    if summary.get("stopped") and any("stopped at step" in w for w in whys):
        lines += [f"The runs that stopped are listed in `{summary['stopped']}`. A preset whose run "
                  "stops where the default's runs on cannot stand in for the default in that scene, "
                  "whatever its other seeds measure.", ""]
    return "\n".join(lines)


def main(argv=None):
    io = verdicts.report_inputs(argv, __doc__, ROOT, "presets.json", "presets-{size}.json", "PRESETS-{size}.md")
    summary = {"size": io["size"], "rules": io["rules_name"], "data": io["data_name"],
               "level": io["rules"]["level"],
               "stopped": io["stopped_name"], "pairing": io["rules"].get("pairing", "independent"),
               "comparisons": summarize(io["rules"], io["table"], io["seeds"], io["size"], io["stopped"])}
    io["json"].write_text(json.dumps(summary, indent=1, allow_nan=False) + "\n")
    io["page"].write_text(page(summary, io["size"]))
    for e in summary["comparisons"]:
        print(f"{e['scene']} mu={e['mu']} {e['preset']} {e['measure']}: {e['test']['verdict']} "
              f"(power: {e['power']['verdict']})")
    print(f"presets_report: wrote {io['json']} and {io['page']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

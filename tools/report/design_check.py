#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Can a rules file's design reach its own thresholds? From a pilot (the per-seed measures of
earlier runs, never the registered seeds), the interval half-width each claim and each
control will have at the registered number of seeds:

    PYTHONPATH=tools /usr/bin/python3 tools/report/design_check.py --size quick \\
        [--rules examples/verdicts/rules-v2.json] [--pilot examples/verdicts/quick.csv] \\
        [--page examples/verdicts/DESIGN-quick.md]

Per claim, with n the registered seeds per condition and the pilot's spread over seeds:

  claim h     the half-width of the claim's interval at n (a value: t s / sqrt(n); two
              conditions: Welch's, relative to the reference's mean for a relative effect)
  can decide  yes when h is below the threshold's distance from the null (0 for a two-condition
              claim; the threshold itself otherwise), so that an effect at the pilot's size, or
              none, can land wholly on one side
  control h   the control's half-width at n (an 'aa' control: n/2 against n/2)
  control can fail  yes when the control's pilot effect, with h on either side, lies wholly
              on the not-reproduced side of the threshold, so the control can come out
              'not reproduced' as it must; no pilot of the control condition: 'no pilot'

A design that cannot decide or whose control cannot fail is no test at that n: add seeds (the
page prints the least n at which each would) before the runs, not after. The pilot's means
stand in for the registered seeds' own, which are unknown when the design is fixed.
"""
import argparse
import json
import math
import sys
from pathlib import Path

from scipy import stats

from epicell2d import verdicts

ROOT = Path(__file__).resolve().parents[2]


def ensemble_name(condition, size):
    scene, _, rest = condition.partition("-")
    return f"{scene}-{size}" + (f"-{rest}" if rest else "")


def spread(values):
    n = len(values)
    mean = sum(values) / n
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))


def half_width(sa, na, sb=None, nb=None, level=0.95, scale=1.0):
    """The expected half-width: one sample (sd sa, na seeds) or Welch's two (sb, nb)."""
    if sb is None:
        return stats.t.ppf(0.5 + level / 2, na - 1) * sa / math.sqrt(na) / scale
    va, vb = sa * sa / na, sb * sb / nb
    df = (va + vb) ** 2 / (va * va / (na - 1) + vb * vb / (nb - 1)) if va + vb > 0 else na + nb - 2
    return stats.t.ppf(0.5 + level / 2, df) * math.sqrt(va + vb) / scale


def least_n(fits, start, limit=400):
    """The least seeds per condition n >= 4 at which fits(n) holds (None beyond limit)."""
    for n in range(max(4, start), limit + 1, 2):
        if fits(n):
            return n
    return None


def check(claim, table, size, n, level):
    m, kind = claim["measure"], claim["effect"]
    cond = ensemble_name(claim["condition"], size)
    ref = ensemble_name(claim["reference"], size) if claim.get("reference") else None
    row = {"id": claim["id"], "n": n, "threshold": claim["threshold"], "side": claim["side"]}
    have = lambda e, mm: e in table and mm in table[e] and len(table[e][mm]) >= 3 and all(
        math.isfinite(v) for v in table[e][mm])
    if not have(cond, m) or (ref and not have(ref, m)):
        row["claim"] = "no pilot"
        return row
    ma, sa = spread(table[cond][m])
    thr, above = claim["threshold"], claim["side"] == "above"
    if ref:
        mb, sb = spread(table[ref][m])
        scale = mb if kind == "relative" else 1.0
        effect = (ma - mb) / scale
        h = lambda k: half_width(sa, k, sb, k, level, scale)
        distance = abs(thr)
    else:
        effect, scale = ma, 1.0
        h = lambda k: half_width(sa, k, level=level)
        distance = abs(thr - effect)
    row.update(effect=effect, claim_h=h(n), can_decide=bool(h(n) < distance),
               least_n=least_n(lambda k: h(k) < distance, 4))
    control = claim["control"]
    if control["kind"] == "aa":
        c_effect = 0.0     # the condition against itself: no effect in expectation
        ch = lambda k: half_width(sa, k // 2, sa, k - k // 2, level, scale if ref else 1.0)
    else:
        source = (cond, control["measure"]) if control["kind"] == "measure" else \
            (ensemble_name(control["condition"], size), m) if control["kind"] == "condition" else None
        if control["kind"] == "swapped":
            c_effect, ch = -effect, h
        elif source is None or not have(*source):
            row["control"] = "no pilot"
            return row
        else:
            cm, cs = spread(table[source[0]][source[1]])
            if ref:
                c_effect = (cm - mb) / scale
                ch = lambda k: half_width(cs, k, sb, k, level, scale)
            else:
                c_effect = cm
                ch = lambda k: half_width(cs, k, level=level)
    fails = (lambda k: c_effect + ch(k) < thr) if above else (lambda k: c_effect - ch(k) > thr)
    row.update(control_effect=c_effect, control_h=ch(n), control_can_fail=bool(fails(n)),
               control_least_n=least_n(fails, 4))
    return row


def fmt(x):
    return "-" if x is None else (f"{x:.3g}" if isinstance(x, float) else str(x))


def page(rows, rules_name, pilot_name, size, level):
    yes = lambda b: "yes" if b else "**no**"
    lines = [f"# Design check of {rules_name} ({size} size)", "",
             f"Written by `tools/report/design_check.py --size {size}` from the pilot `{pilot_name}` "
             f"(earlier seeds, not the registered ones), at the rules' level of {level:.0%}. For each "
             "claim: the half-width its interval will have at the registered seeds per condition "
             "(n), whether that lets it decide, and whether its control can come out 'not "
             "reproduced' (the control's pilot effect plus or minus its half-width wholly on the "
             "not-reproduced side). 'least n': the seeds per condition at which it would.", "",
             "| claim | n | pilot effect | claim half-width | can decide (least n) | control's pilot effect "
             "| control half-width | control can fail (least n) | threshold |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        if r.get("claim") == "no pilot":
            lines.append(f"| {r['id']} | {r['n']} | no pilot of the measure | | | | | | {r['side']} {fmt(r['threshold'])} |")
            continue
        ctl = ("no pilot of the control", "", "") if r.get("control") == "no pilot" else (
            fmt(r["control_effect"]), fmt(r["control_h"]),
            f"{yes(r['control_can_fail'])} ({fmt(r['control_least_n'])})")
        lines.append(f"| {r['id']} | {r['n']} | {fmt(r['effect'])} | {fmt(r['claim_h'])} | "
                     f"{yes(r['can_decide'])} ({fmt(r['least_n'])}) | {ctl[0]} | {ctl[1]} | {ctl[2]} | "
                     f"{r['side']} {fmt(r['threshold'])} |")
    checked = [r for r in rows if "claim_h" in r]
    lines += ["", f"Of {len(rows)} claims, {len(checked)} have a pilot; of those "
              f"{sum(r['can_decide'] for r in checked)} can decide at the registered seeds, and "
              f"{sum(bool(r.get('control_can_fail')) for r in checked)} have a control that can fail "
              f"({sum(r.get('control') == 'no pilot' for r in checked)} controls have no pilot).", ""]
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", choices=("quick", "paper"), default="quick")
    ap.add_argument("--rules", default=str(ROOT / "examples" / "verdicts" / "rules-v2.json"))
    ap.add_argument("--pilot", default=None)
    ap.add_argument("--page", default=None)
    args = ap.parse_args(argv)
    rules = json.loads(Path(args.rules).read_text())
    pilot = Path(args.pilot or ROOT / "examples" / "verdicts" / f"{args.size}.csv")
    table, _ = verdicts.read_measures(pilot)
    first, last = rules["seeds"][args.size]
    n = int(last) - int(first) + 1
    rows = [check(c, table, args.size, n, rules["level"]) for c in rules["claims"]]
    name = lambda p: str(Path(p).resolve().relative_to(ROOT)) if Path(p).resolve().is_relative_to(ROOT) else str(p)
    out = Path(args.page or ROOT / "examples" / "verdicts" / f"DESIGN-{args.size}.md")
    out.write_text(page(rows, name(args.rules), name(pilot), args.size, rules["level"]))
    for r in rows:
        print(f"{r['id']}: " + ("no pilot" if "claim_h" not in r else
              f"can decide {r['can_decide']}, control can fail {r.get('control_can_fail', r.get('control'))}"))
    print(f"design_check: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

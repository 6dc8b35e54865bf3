#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Can a rules file's design reach its own thresholds? From a pilot (the per-seed measures of
earlier runs, never the registered seeds), the interval each claim and each control will
have at the registered number of seeds, and whether that is enough:

    PYTHONPATH=tools /usr/bin/python3 tools/report/design_check.py --size quick \\
        [--rules examples/verdicts/rules-v2.json] [--pilot examples/verdicts/quick.csv] \\
        [--page examples/verdicts/DESIGN-quick.md]

The check mirrors epicell2d.verdicts on the scale a verdict is taken on: a value's mean, a
difference of means, or for a relative effect the log of the ratio of means (independent
conditions) or the mean per-seed log ratio (a claim with "pairing": "seed", which the pilot's
shared seeds give). Per claim, with n the registered seeds per condition, se the pilot's
standard error at n and t the rules' two-sided quantile:

  claim h       the half-width t se at n (log scale for a relative effect)
  can decide    yes when the pilot's effect lies at least (t + z) se from the threshold,
                z = 0.84: a power of 80% that an effect of the pilot's size lands wholly on
                one side
  control h     the control's half-width at n (an 'aa' control: n/2 seeds against n - n/2,
                each on the condition's own mean)
  control can fail  yes when the control's pilot effect lies at least (t + z) se on the
                not-reproduced side of the threshold: a power of 80% that the control comes
                out 'not reproduced', as it must; 'no pilot' without pilot data

A design that cannot decide or whose control cannot fail is no test at that n: add seeds (the
page prints the least n at which each would) before the runs, not after. The pilot's means
and spreads stand in for the registered seeds' own, which are unknown when the design is
fixed.
"""
import argparse
import hashlib
import json
import math
import statistics
import subprocess
import sys
from pathlib import Path

import numpy as np
from scipy import stats

from epicell2d import verdicts

ROOT = Path(__file__).resolve().parents[2]


ensemble_name = verdicts.ensemble_name


POWER_Z = 0.8416      # one-sided normal quantile of a power of 80%


def spread(values):
    n = len(values)
    mean = sum(values) / n
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))


def welch_df(va, vb, na, nb):
    if va + vb == 0.0:
        return na + nb - 2
    return (va + vb) ** 2 / (va * va / (na - 1) + vb * vb / (nb - 1))


def half_width(sa, na, sb=None, nb=None, level=0.95, scale=1.0):
    """The half-width t se: one sample (sd sa, na seeds) or Welch's two (sb, nb), each sd over
    `scale`."""
    if sb is None:
        return stats.t.ppf(0.5 + level / 2, na - 1) * sa / math.sqrt(na) / scale
    va, vb = (sa / scale) ** 2 / na, (sb / scale) ** 2 / nb
    return stats.t.ppf(0.5 + level / 2, welch_df(va, vb, na, nb)) * math.sqrt(va + vb)


LEAST_N_LIMIT = 400


def least_n(fits, start, limit=LEAST_N_LIMIT):
    """The least seeds per condition n >= 4 at which fits(n) holds (None beyond limit)."""
    for n in range(max(4, start), limit + 1):
        if fits(n):
            return n
    return None


class Plan:
    """An interval's effect and its standard error and degrees of freedom as functions of the
    seeds per condition n, on the scale the verdict is taken on."""

    def __init__(self, effect, se, df, pilot_df=None):
        self.effect, self.se, self.df, self.pilot_df = effect, se, df, pilot_df

    def inflated(self, upper):
        """The plan with the pilot's sd at its `upper` one-sided confidence limit (e.g. 0.8:
        the sd that the pilot's seeds exceed with a chance of 80%), sqrt(df / chi2_(1-upper))
        times the pilot's: a design set on a few pilot seeds would otherwise count on an sd
        that is often too small."""
        k = math.sqrt(self.pilot_df / stats.chi2.ppf(1.0 - upper, self.pilot_df))
        return Plan(self.effect, lambda n: k * self.se(n), self.df, self.pilot_df)

    def t(self, n, level):
        return stats.t.ppf(0.5 + level / 2, self.df(n))

    def half(self, n, level):
        return self.t(n, level) * self.se(n)

    def gap(self, threshold, above):
        """How far the effect lies on the `above` side of the threshold (negative: the other)."""
        return (self.effect - threshold) if above else (threshold - self.effect)

    def power(self, threshold, n, level, above):
        """The chance, at the plan's effect, that the interval at n lies wholly on the `above`
        side of the threshold: Phi(gap / se - t) (a plan without spread: 1 or 0)."""
        gap, se = self.gap(threshold, above), self.se(n)
        if se == 0.0:
            return 1.0 if gap > 0 else 0.0
        return float(stats.norm.cdf(gap / se - self.t(n, level)))

    def clears(self, threshold, n, level, above):
        """The effect lies (t + z) se on the `above` side of the threshold."""
        return self.gap(threshold, above) >= (self.t(n, level) + POWER_Z) * self.se(n)


def one_sample(values):
    m, s = spread(values)
    return Plan(m, lambda n: s / math.sqrt(n), lambda n: n - 1, len(values) - 1)


def two_samples(a, b, relative):
    (ma, sa), (mb, sb) = spread(a), spread(b)
    if relative:
        effect, ra, rb = math.log(ma / mb), sa / ma, sb / mb
    else:
        effect, ra, rb = ma - mb, sa, sb
    return Plan(effect, lambda n: math.sqrt((ra * ra + rb * rb) / n),
                lambda n: welch_df(ra * ra / n, rb * rb / n, n, n), min(len(a), len(b)) - 1)


def paired(a, b, relative):
    d = [math.log(x / y) if relative else x - y for x, y in zip(a, b)]
    return one_sample(d)


def halves(values, relative):
    """An 'aa' control: the condition against itself, n/2 seeds against n - n/2."""
    m, s = spread(values)
    r = s / abs(m) if relative else s
    return Plan(0.0, lambda n: r * math.sqrt(1.0 / (n // 2) + 1.0 / (n - n // 2)),
                lambda n: welch_df(r * r / (n // 2), r * r / (n - n // 2), n // 2, n - n // 2),
                len(values) - 1)


def check(claim, table, seeds, size, n, level, sd_upper=None):
    """One claim's row of the design page at n seeds per condition. With `sd_upper`, every
    plan's sd is taken at that upper confidence limit of the pilot's (Plan.inflated)."""
    grow = (lambda plan: plan.inflated(sd_upper)) if sd_upper else (lambda plan: plan)
    m, kind = claim["measure"], claim["effect"]
    relative = kind == "relative"
    cond = ensemble_name(claim["condition"], size)
    ref = ensemble_name(claim["reference"], size) if claim.get("reference") else None
    row = {"id": claim["id"], "n": n, "threshold": claim["threshold"], "side": claim["side"]}
    have = lambda e, mm: e in table and mm in table[e] and len(table[e][mm]) >= 3 and all(
        math.isfinite(v) for v in table[e][mm])
    if not have(cond, m) or (ref and not have(ref, m)):
        row["claim"] = "no pilot"
        row["why_no_pilot"] = lacks(table, [cond, ref], m)
        return row
    thr = math.log1p(claim["threshold"]) if relative else claim["threshold"]
    above = claim["side"] == "above"
    if ref and claim.get("pairing") == "seed":
        common = sorted(set(seeds[cond]) & set(seeds[ref]))
        if len(common) < 3:
            row.update(claim="no pilot", why_no_pilot=f"fewer than 3 seeds that {cond} and {ref} share")
            return row
        pick = lambda e: [table[e][m][seeds[e].index(sd)] for sd in common]
        plan = paired(pick(cond), pick(ref), relative)
    elif ref:
        plan = two_samples(table[cond][m], table[ref][m], relative)
    else:
        plan = one_sample(table[cond][m])
    plan = grow(plan)
    # what the pilot cannot tell: a measure without spread (an inflated zero is zero)
    row["no_spread"] = plan.se(1) == 0.0
    pre = claim.get("precondition")
    if pre is not None:
        # verdicts_report decides the precondition as a value claim on the same seeds: can it
        # come out reproduced at n? Without that the claim will be 'not testable'
        pre_cond = ensemble_name(pre.get("condition", claim["condition"]), size)
        if have(pre_cond, pre["measure"]):
            p_plan = grow(one_sample(table[pre_cond][pre["measure"]]))
            row["precondition"] = {"measure": pre["measure"], "condition": pre_cond, "side": pre["side"],
                                   "threshold": pre["threshold"], "effect": p_plan.effect,
                                   "holds": bool(p_plan.clears(pre["threshold"], n, level, pre["side"] == "above"))}
        else:
            row["precondition"] = {"measure": pre["measure"], "condition": pre_cond, "holds": None}
    row.update(effect=plan.effect, claim_h=plan.half(n, level),
               decide_power=plan.power(thr, n, level, True) + plan.power(thr, n, level, False),
               can_decide=bool(plan.clears(thr, n, level, True) or plan.clears(thr, n, level, False)),
               least_n=least_n(lambda k: plan.clears(thr, k, level, True) or plan.clears(thr, k, level, False), 4))
    control = claim["control"]
    if control["kind"] == "aa":
        c_plan = grow(halves(table[cond][m], relative))
    elif control["kind"] == "swapped":
        c_plan = Plan(-plan.effect, plan.se, plan.df, plan.pilot_df)
    elif control["kind"] == "twin":
        # as judge() takes it: the condition against its twin, seed by seed
        twin = ensemble_name(control["condition"], size)
        shared = sorted(set(seeds.get(twin, [])) & set(seeds[cond])) if have(twin, m) else []
        if len(shared) < 3:
            row["control"] = "no pilot"
            row["why_no_pilot"] = "the control: " + (lacks(table, [twin], m) if not have(twin, m) else
                                                     f"fewer than 3 seeds that {cond} and {twin} share")
            return row
        c_plan = grow(paired([table[cond][m][seeds[cond].index(sd)] for sd in shared],
                             [table[twin][m][seeds[twin].index(sd)] for sd in shared], relative))
    else:
        source = (cond, control["measure"]) if control["kind"] == "measure" else \
            (ensemble_name(control["condition"], size), m)
        if not have(*source):
            row["control"] = "no pilot"
            row["why_no_pilot"] = "the control: " + lacks(table, [source[0]], source[1])
            return row
        values = table[source[0]][source[1]]
        shared = sorted(set(seeds[source[0]]) & set(seeds[ref])) if ref else []
        if ref and claim.get("pairing") == "seed" and len(shared) >= 3:
            # as judge() pairs it: the control's seeds against the reference's, seed by seed
            c_plan = paired([table[source[0]][source[1]][seeds[source[0]].index(sd)] for sd in shared],
                            [table[ref][m][seeds[ref].index(sd)] for sd in shared], relative)
        else:
            c_plan = two_samples(values, table[ref][m], relative) if ref else one_sample(values)
        c_plan = grow(c_plan)
    # the control must land on the not-reproduced side: below an 'above' threshold
    fails = lambda k: c_plan.clears(thr, k, level, not above)
    row.update(control_effect=c_plan.effect, control_h=c_plan.half(n, level),
               control_can_fail=bool(fails(n)), control_least_n=least_n(fails, 4),
               control_power=c_plan.power(thr, n, level, not above))
    # a claim is decided only when both happen; taken as independent (the same seeds give both,
    # so this is a rough figure): 80% each is 64% together
    row["joint_power"] = row["decide_power"] * row["control_power"]
    return row


def lacks(table, ensembles, measure):
    """Why a pilot cannot stand for a measure: which ensemble has too few seeds or a seed
    without a value."""
    for e in ensembles:
        if e is None:
            continue
        values = table.get(e, {}).get(measure, [])
        if len(values) < 3:
            return f"{e} has {len(values)} pilot seeds of {measure} (3 needed)"
        if not all(math.isfinite(v) for v in values):
            return f"a pilot seed of {e} has no value of {measure}"
    return "no pilot"


def conditions_of(claim, size):
    """The ensembles a claim's verdict runs on: its condition, its reference and a control
    condition."""
    names = [claim["condition"], claim.get("reference"),
             claim["control"].get("condition") if claim["control"]["kind"] in verdicts.CONDITION_CONTROLS else None]
    return [ensemble_name(c, size) for c in names if c]


def per_condition(claims, rows, size, table):
    """Per ensemble: the runs the registration asks for (the most seeds of a claim that uses
    it), the least seeds at which every claim on it can decide and every control fail (None
    when one cannot within least_n's limit; claims without a pilot left out and counted), and
    the pilot's mean CPU seconds per run."""
    out = {}
    for claim, row in zip(claims, rows):
        need = None
        if "claim_h" in row:
            wants = [row["least_n"]] + ([row["control_least_n"]] if "control_least_n" in row else [])
            need = None if None in wants else max(wants)
        for e in conditions_of(claim, size):
            c = out.setdefault(e, {"runs": 0, "least_n": 0, "unreachable": [], "no_pilot": [],
                                   "cpu_s": None})
            c["runs"] = max(c["runs"], row["n"])
            if "claim_h" not in row or row.get("control") == "no pilot":
                c["no_pilot"].append(row["id"])
            elif need is None:
                c["unreachable"].append(row["id"])
            else:
                c["least_n"] = max(c["least_n"], need)
    for e, c in out.items():
        cpu = table.get(e, {}).get("cpu_s")
        c["cpu_s"] = sum(cpu) / len(cpu) if cpu else None
    return out


def condition_lines(conds):
    lines = ["", "Per condition: the runs the registration asks for (n, the most seeds of a claim "
             "on it), the least seeds at which every claim on it with a pilot can decide and its "
             "control fail, and the CPU time at the pilot's mean per run.", "",
             "| condition | n | CPU per run (min) | CPU at n (h) | least n | CPU at least n (h) "
             "| claims that no n reaches | claims without a pilot |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    total = {"n": 0.0, "least": 0.0}
    for e, c in sorted(conds.items()):
        m = c["cpu_s"] / 60 if c["cpu_s"] else None
        at = lambda k: None if m is None or not k else k * m / 60
        if m is not None:
            total["n"] += at(c["runs"])
            total["least"] += at(max(c["least_n"], c["runs"]))
        lines.append(f"| {e} | {c['runs']} | {fmt(m)} | {fmt(at(c['runs']))} | {c['least_n'] or '-'} | "
                     f"{fmt(at(max(c['least_n'], c['runs'])))} | {', '.join(c['unreachable']) or '-'} | "
                     f"{', '.join(c['no_pilot']) or '-'} |")
    lines += ["", f"CPU time of the conditions with a pilot: {total['n']:.1f} h at n, "
              f"{total['least']:.1f} h at the larger of n and the least n (one core; the "
              "conditions without a pilot's CPU time are not counted)."]
    return lines


def register(claims, rows, size, rule):
    """The seeds a registration's rule gives each claim, from the pilot's least n (`rows`,
    check()'s, in the claims' order). The rule ("seed_rule" of the registration): a claim
    needs the least n at which it can decide and its control can fail; a condition runs the
    most any claim on it needs, but at least `least` and at most `most` seeds (a claim that
    no n up to the limit lets decide counts as needing `most`; a claim or control without a
    pilot, `no_pilot`); a claim is decided on the seeds all its conditions have, from `first`.
    Returns {claim id: {"seeds": {size: [first, last]}, "why_seeds": ...}}."""
    least, most, first = int(rule["least"]), int(rule["most"]), int(rule["first"])
    needs, runs = {}, {}
    for claim, row in zip(claims, rows):
        if "claim_h" not in row or row.get("control") == "no pilot":
            need, why = int(rule["no_pilot"]), f"no pilot ({row.get('why_no_pilot', 'none')})"
            gaps = []
        else:
            need = max(most if v is None else v for v in (row["least_n"], row["control_least_n"]))
            why = (f"decides from {fmt(row['least_n'])} seeds, its control fails from "
                   f"{fmt(row['control_least_n'])} ('-': no n up to {LEAST_N_LIMIT})")
            gaps = [(what, v) for what, v in (("decide", row["least_n"]), ("fail its control", row["control_least_n"]))]
        needs[claim["id"]] = (need, why, gaps)
        for e in conditions_of(claim, size):
            runs[e] = max(runs.get(e, least), min(max(need, least), most))
    out = {}
    for claim in claims:
        n = min(runs[e] for e in conditions_of(claim, size))
        need, why, gaps = needs[claim["id"]]
        short = [what for what, v in gaps if v is None or v > n]
        note = f"; at {n} seeds it cannot {' or '.join(short)}{verdicts.NO_TEST}" if short else ""
        out[claim["id"]] = {"seeds": {size: [first, first + n - 1]},
                            "why_seeds": f"{why}; its conditions run {n} seeds{note}"}
    return out


def with_more_pilot(table, seeds, more, more_seeds, path):
    """The pilot with the runs of another measures CSV (`more`, `more_seeds`: read_measures'):
    ensembles of their own, or new measures of the pilot's own runs (a measure added to
    measures.py after the pilot was measured, its runs measured again: the same seeds, and
    every measure the pilot has in it and equal). Anything else gives a run twice, refused."""
    table = {e: dict(m) for e, m in table.items()}
    seeds = dict(seeds)
    for e, measured in more.items():
        if e not in table:
            table[e], seeds[e] = dict(measured), more_seeds[e]
            continue
        shared = set(measured) & set(table[e])
        # measures.py writes every measure: a file without all of the pilot's proves nothing
        if (more_seeds[e] != seeds[e] or shared != set(table[e]) or not set(measured) - shared
                or any(not np.allclose(measured[m], table[e][m], rtol=1e-9, atol=0, equal_nan=True)
                       for m in shared)):
            raise SystemExit(f"design_check: --more-pilot {path}: ensemble {e} is in the pilot "
                             "already: give each run once (new measures of the same runs only: "
                             "the same seeds, and every measure the pilot has unchanged)")
        table[e].update({m: v for m, v in measured.items() if m not in shared})
    return table, seeds


def pilot_record(path, table, seeds, claims, size, first):
    """What a registration was set on: the pilot file, its SHA-256, its seeds per ensemble a
    claim uses, and the commit of the tools. Refuses a pilot with a seed from `first` on:
    the registered seeds must be new."""
    used = {e for c in claims for e in conditions_of(c, size)}
    late = sorted(f"{e} seed {sd}" for e in used for sd in seeds.get(e, []) if sd >= first)
    if late:
        raise SystemExit(f"design_check: --register: the pilot {path} holds registered seeds "
                         f"({', '.join(late)}): a pilot must be of earlier seeds")
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True,
                            text=True).stdout.strip() or None
    rel = Path(path).resolve()
    return {"file": str(rel.relative_to(ROOT)) if rel.is_relative_to(ROOT) else str(path),
            "sha256": hashlib.sha256(Path(path).read_bytes()).hexdigest(),
            "seeds": {e: seeds[e] for e in sorted(used) if e in seeds}, "tools_commit": commit}


def equivalence_power(bias, se, df, lower, upper, level):
    """The chance that a two one-sided tests' interval (level, e.g. 90%) of an effect with
    true value `bias` and standard error `se` lies inside (lower, upper): the normal
    approximation Phi((upper - bias) / se - t) + Phi((bias - lower) / se - t) - 1."""
    t = stats.t.ppf(0.5 + level / 2.0, df)
    return max(0.0, stats.norm.cdf((upper - bias) / se - t) + stats.norm.cdf((bias - lower) / se - t) - 1.0)


def preset_rows(presets, table, seeds, size, n, sd_upper=None):
    """Can the presets' equivalence rules (presets-v2.json) be met at n seeds per setting,
    with a power of 80%? On the verdict's scale (the log ratio for a relative margin, whose
    bounds are log(1 - margin) and log(1 + margin)):
      - with a pilot of the preset (3 seeds or more), at the pilot's bias and spread: per-seed
        differences when the rules pair by seed ("pairing": "seed"), else two independent sets;
      - without one, at best: no bias at all, the default's spread for both settings
        (independent), which a preset with a bias can only do worse than.
    With `sd_upper` the pilot's sd is taken at that upper confidence limit (Plan.inflated).
    Per pair and measure: the basis, the bias and spread, whether n is enough and the least n
    that is ('no pilot' without 3 seeds of the default)."""
    level, paired_rules = presets["level"], presets.get("pairing") == "seed"
    rows = []
    for pair in presets["pairs"]:
        default = f"{pair['scene']}-{size}-mu{pair['mu']}"
        cheap = f"{default}-{pair['preset']}"
        for rule in presets["measures"]:
            m, relative = rule["measure"], rule["effect"] == "relative"
            row = {"pair": f"{pair['scene']} mu = {pair['mu']}, {pair['preset']}", "measure": m,
                   "margin": rule["margin"], "n": n}
            ok = lambda e: len(table.get(e, {}).get(m, [])) >= 3 and all(math.isfinite(v) for v in table[e][m])
            if not ok(default):
                row["spread"] = None
                rows.append(row)
                continue
            if ok(cheap) and paired_rules and len(set(seeds[cheap]) & set(seeds[default])) >= 3:
                common = sorted(set(seeds[cheap]) & set(seeds[default]))
                pick = lambda e: [table[e][m][seeds[e].index(sd)] for sd in common]
                plan, basis = paired(pick(cheap), pick(default), relative), "preset pilot, paired"
            elif ok(cheap):
                plan, basis = two_samples(table[cheap][m], table[default][m], relative), "preset pilot"
            else:
                mean, sd = spread(table[default][m])
                r = sd / abs(mean) if relative else sd
                plan = Plan(0.0, lambda k, r=r: r * math.sqrt(2.0 / k), lambda k: 2 * k - 2, len(table[default][m]) - 1)
                basis = "best case: no bias, the default's spread"
            if sd_upper:
                plan = plan.inflated(sd_upper)
            lower, upper = ((math.log1p(-rule["margin"]), math.log1p(rule["margin"])) if relative
                            else (-rule["margin"], rule["margin"]))
            enough = lambda k, plan=plan, lower=lower, upper=upper: equivalence_power(
                plan.effect, plan.se(k), plan.df(k), lower, upper, level) >= 0.8
            row.update(basis=basis, bias=plan.effect, spread=plan.se(1), enough=bool(enough(n)),
                       least_n=least_n(enough, 4))
            rows.append(row)
    return rows


def preset_seeds(presets, size, default):
    """The seeds each setting of a presets file runs at `size`: its registered span
    ("seeds": {SIZE: [first, last]}), else `default`."""
    span = presets.get("seeds", {}).get(size)
    return int(span[1]) - int(span[0]) + 1 if span else default


def preset_lines(rows, presets_name, level, sd_upper=None):
    yes = lambda b: "yes" if b else "**no**"
    lines = ["", f"## The presets ({presets_name})", "",
             f"Can a preset be shown equivalent to the default at n seeds each? The chance that its "
             f"{level:.0%} interval (two one-sided tests) lies inside the margin must be 80%, at the "
             "preset pilot's bias and spread where there is one, else at best: no bias and the "
             "default's spread (`preset_rows`). Bias and spread (the sd of one seed, or of one "
             "seed's difference) on the verdict's scale: the log ratio for a relative margin"
             + (f"; a pilot's sd taken at its {sd_upper:.0%} upper confidence limit, as the claims' are."
                if sd_upper else "."), "",
             "| pair | measure | margin | basis | bias | spread | n | can be equivalent (least n) |",
             "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        if r["spread"] is None:
            lines.append(f"| {r['pair']} | {r['measure']} | {fmt(r['margin'])} | no pilot | | | {r['n']} | |")
            continue
        lines.append(f"| {r['pair']} | {r['measure']} | {fmt(r['margin'])} | {r['basis']} | {fmt(r['bias'])} | "
                     f"{fmt(r['spread'])} | {r['n']} | {yes(r['enough'])} ({fmt(r['least_n'])}) |")
    have = [r for r in rows if r["spread"] is not None]
    lines += ["", f"Of {len(rows)} pairs of a preset and a measure, {len(have)} have a pilot; at n = "
              f"{rows[0]['n'] if rows else '-'}, {sum(r['enough'] for r in have)} can come out equivalent."]
    return lines


def fmt(x):
    return "-" if x is None else (f"{x:.3g}" if isinstance(x, float) else str(x))


def page(rows, rules_name, pilot_name, size, level, conds=None):
    yes = lambda b: "yes" if b else "**no**"
    shown = pilot_name if pilot_name.startswith("`") else f"`{pilot_name}`"   # one file, or a list
    lines = [f"# Design check of {rules_name} ({size} size)", "",
             f"Written by `tools/report/design_check.py --size {size}` from the pilot {shown} "
             f"(earlier seeds, not the registered ones), at the rules' level of {level:.0%}. For each "
             "claim: the half-width its interval will have at the registered seeds per condition "
             "(n), whether that lets it decide, and whether its control can come out 'not "
             "reproduced', each with a power of 80% at the pilot's effect (the tool's docstring); "
             "'both': the chance that the claim decides and its control fails, taken as independent. "
             "Effects and half-widths are on the verdict's scale: the log ratio for a relative "
             "effect. 'least n': the seeds per condition at which it would.", "",
             "| claim | n | pilot effect | claim half-width | can decide (least n) | control's pilot effect "
             "| control half-width | control can fail (least n) | both | threshold |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        if r.get("claim") == "no pilot":
            lines.append(f"| {r['id']} | {r['n']} | no pilot of the measure | | | | | | | {r['side']} {fmt(r['threshold'])} |")
            continue
        ctl = ("no pilot of the control", "", "", "") if r.get("control") == "no pilot" else (
            fmt(r["control_effect"]), fmt(r["control_h"]),
            f"{yes(r['control_can_fail'])} ({fmt(r['control_least_n'])})", f"{r['joint_power']:.0%}")
        lines.append(f"| {r['id']} | {r['n']} | {fmt(r['effect'])} | {fmt(r['claim_h'])} | "
                     f"{yes(r['can_decide'])} ({fmt(r['least_n'])}) | {ctl[0]} | {ctl[1]} | {ctl[2]} | "
                     f"{ctl[3]} | {r['side']} {fmt(r['threshold'])} |")
    checked = [r for r in rows if "claim_h" in r]
    lines += ["", f"Of {len(rows)} claims, {len(checked)} have a pilot; of those "
              f"{sum(r['can_decide'] for r in checked)} can decide at the registered seeds, and "
              f"{sum(bool(r.get('control_can_fail')) for r in checked)} have a control that can fail "
              f"({sum(r.get('control') == 'no pilot' for r in checked)} controls have no pilot)."]
    both = sorted(r["joint_power"] for r in checked if r.get("can_decide") and r.get("control_can_fail"))
    if both:
        lines += ["", f"A claim is decided only when it lands on one side and its control comes out "
                  f"not reproduced. Taken as independent, the chance of both at the pilot's effects "
                  f"is {both[0]:.0%} to {both[-1]:.0%} for the {len(both)} claims that pass both "
                  f"checks (median {statistics.median(both):.0%}; the column 'both'): the checks ask "
                  "80% of each, which alone would promise only 64% together."]
    pre = [r for r in checked if "precondition" in r and not r["precondition"]["holds"]]
    if pre:
        lines += ["", "A precondition the pilot does not meet with 80% power at n (verdicts_report then "
                  "calls the claim 'not testable', whatever the columns above say): " + "; ".join(
                      f"{r['id']} ({r['precondition']['measure']} of {r['precondition']['condition']}: " + (
                          f"{fmt(r['precondition']['effect'])} in the pilot, to be {r['precondition']['side']} "
                          f"{fmt(r['precondition']['threshold'])})" if r["precondition"]["holds"] is not None
                          else "no pilot)") for r in pre) + "."]
    flat = [r["id"] for r in checked if r.get("no_spread")]
    if flat:
        lines += ["", "Measures without spread in the pilot (every pilot seed gave the same value, so "
                  "the power above is the pilot's value taken as certain, not a power): "
                  + ", ".join(flat) + "."]
    if conds:
        lines += condition_lines(conds)
    return "\n".join(lines + [""])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", choices=("quick", "paper"), default="quick")
    ap.add_argument("--rules", default=str(ROOT / "examples" / "verdicts" / "rules-v2.json"))
    ap.add_argument("--pilot", default=None)
    ap.add_argument("--page", default=None)
    ap.add_argument("--presets", help="a presets rules file (presets-v2.json): can its equivalence "
                    "tests be met at --preset-seeds seeds each?")
    ap.add_argument("--preset-seeds", type=int, default=8, help="the seeds each of the presets' "
                    "settings runs, when the presets file registers none at --size")
    ap.add_argument("--more-pilot", "--preset-pilot", dest="more_pilot", action="append", default=[],
                    help="a CSV of measures.py with more pilot runs (the presets' SCENE-SIZE-muMU-PRESET, "
                    "a twin's ...-streamK) or new measures of the pilot's own runs "
                    "(with_more_pilot), read beside --pilot for the page; not with --register, "
                    "whose seeds rest on the one pilot it records")
    ap.add_argument("--register", action="store_true", help="--rules is a registration that "
                    "extends another rules file: write its claims' seeds by its seed_rule (register())")
    args = ap.parse_args(argv)
    rules = verdicts.load_rules(args.rules)
    pilot = Path(args.pilot or ROOT / "examples" / "verdicts" / f"{args.size}.csv")
    table, seeds = verdicts.read_measures(pilot)

    # a registration's seed rule may take the pilot's sd at an upper confidence limit
    sd_upper = rules.get("seed_rule", {}).get("sd_upper")

    def registered(claim):    # the claim's own seeds at this size win over the file's
        first, last = verdicts.registered_seeds(claim, rules, args.size)
        if last is None:
            raise SystemExit(f"design_check: claim {claim['id']}: no registered seeds at the "
                             f"{args.size} size (the rules' \"seeds\": {{\"{args.size}\": [first, last]}})")
        return last - first + 1
    if args.register and args.more_pilot:
        raise SystemExit("design_check: --register sets the seeds on --pilot alone (the pilot it "
                         "records); run --more-pilot without --register")
    if args.register:
        raw = json.loads(Path(args.rules).read_text())
        if "extends" not in raw or "seed_rule" not in raw:
            raise SystemExit(f"design_check: --register: {args.rules} must extend a rules file and "
                             "give its seed_rule")
        rows = [check(c, table, seeds, args.size, 4, rules["level"], sd_upper) for c in rules["claims"]]
        raw["pilot"] = pilot_record(pilot, table, seeds, rules["claims"], args.size, int(raw["seed_rule"]["first"]))
        raw["claims"] = register(rules["claims"], rows, args.size, raw["seed_rule"])
        Path(args.rules).write_text(json.dumps(raw, indent=1) + "\n")
        rules = verdicts.load_rules(args.rules)
    name = lambda p: str(Path(p).resolve().relative_to(ROOT)) if Path(p).resolve().is_relative_to(ROOT) else str(p)
    for extra in args.more_pilot:
        table, seeds = with_more_pilot(table, seeds, *verdicts.read_measures(extra), extra)
    rows = [check(c, table, seeds, args.size, registered(c), rules["level"], sd_upper) for c in rules["claims"]]
    out = Path(args.page or ROOT / "examples" / "verdicts" / f"DESIGN-{args.size}.md")
    conds = per_condition(rules["claims"], rows, args.size, table)
    pilots = " and ".join(f"`{name(p)}`" for p in [pilot, *args.more_pilot])
    text = page(rows, name(args.rules), pilots, args.size, rules["level"], conds)
    if args.presets:
        presets = verdicts.load_rules(args.presets)
        text += "\n".join(preset_lines(preset_rows(presets, table, seeds, args.size,
                                                    preset_seeds(presets, args.size, args.preset_seeds), sd_upper),
                                        name(args.presets), presets["level"], sd_upper) + [""])
    out.write_text(text)
    for r in rows:
        print(f"{r['id']}: " + ("no pilot" if "claim_h" not in r else
              f"can decide {r['can_decide']}, control can fail {r.get('control_can_fail', r.get('control'))}"))
    print(f"design_check: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""A claim decided over seeds, as a referee would: the seeds are the independent units
(not contacts, cells or frames), the effect has a 95% interval over them, and a rule
fixed before the runs turns the interval into a verdict.

    effect = verdicts.mean_interval(values)                   # one measure, one value per seed
    effect = verdicts.difference_interval(values_a, values_b)  # condition a minus condition b
    verdicts.verdict(effect, threshold=0.0, side="above")      # reproduced | not reproduced |
                                                               # inconclusive
    verdicts.seeds_needed(effect, threshold=0.0)               # seeds per condition to decide
    verdicts.equivalence(values_a, values_b, margin=0.05, relative=True)   # a setting against
                                                               # another: equivalent within +-margin

The rule, per claim: the claim holds on one side of a threshold. The verdict is
"reproduced" when the whole interval lies on the paper's side, "not reproduced" when it
lies wholly on the other side, and "inconclusive" when it straddles the threshold;
seeds_needed then estimates how many seeds would decide it (the same spread assumed).
A test is trusted only after it has come out "not reproduced" on a control, a case where
the claim must fail (control_ok).
"""
import argparse
import csv
import json
import math
from collections import defaultdict
from pathlib import Path
from typing import NamedTuple

import numpy as np
from scipy import stats

VERDICTS = ("reproduced", "not reproduced", "inconclusive")


class Interval(NamedTuple):
    effect: float     # the mean (or the difference of the means)
    lo: float
    hi: float
    n: int            # seeds (per condition, the smaller of the two for a difference)
    spread: float     # the standard error of the effect times sqrt(n)
    level: float
    df: float         # degrees of freedom of the t quantile


def _values(values, what):
    v = np.asarray(values, float).ravel()
    if v.size < 2:
        raise ValueError(f"{what}: an interval needs at least 2 seeds, got {v.size}")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{what}: non-finite values {v.tolist()}")
    return v


def mean_interval(values, level=0.95):
    """The mean over seeds with its two-sided t interval."""
    v = _values(values, "mean_interval")
    n = v.size
    se = v.std(ddof=1) / math.sqrt(n)
    half = stats.t.ppf(0.5 + level / 2, n - 1) * se
    m = float(v.mean())
    return Interval(m, m - half, m + half, n, se * math.sqrt(n), level, n - 1)


def _welch(va, vb, na, nb):
    """Standard error and Welch-Satterthwaite degrees of freedom of two variances of means."""
    se = math.sqrt(va + vb)
    if se == 0.0:
        return se, na + nb - 2
    return se, (va + vb) ** 2 / (va ** 2 / (na - 1) + vb ** 2 / (nb - 1))


def difference_interval(a, b, level=0.95):
    """mean(a) - mean(b) over two independent sets of seeds, Welch's t interval (no equal
    variances assumed)."""
    a, b = _values(a, "difference_interval a"), _values(b, "difference_interval b")
    se, df = _welch(a.var(ddof=1) / a.size, b.var(ddof=1) / b.size, a.size, b.size)
    half = stats.t.ppf(0.5 + level / 2, df) * se
    d = float(a.mean() - b.mean())
    n = min(a.size, b.size)
    return Interval(d, d - half, d + half, n, se * math.sqrt(n), level, df)


def relative_interval(a, b, level=0.95):
    """mean(a) / mean(b) - 1 over two independent sets of seeds of a positive measure: the
    delta method on log(mean a) - log(mean b), with Welch's degrees of freedom, mapped back
    (the interval is not symmetric about the effect)."""
    a, b = _values(a, "relative_interval a"), _values(b, "relative_interval b")
    ma, mb = a.mean(), b.mean()
    if not (ma > 0.0 and mb > 0.0):
        raise ValueError(f"relative_interval: means must be positive ({ma}, {mb})")
    se, df = _welch(a.var(ddof=1) / (a.size * ma ** 2), b.var(ddof=1) / (b.size * mb ** 2),
                    a.size, b.size)
    half = stats.t.ppf(0.5 + level / 2, df) * se
    log_ratio = math.log(ma / mb)
    n = min(a.size, b.size)
    # spread on the relative scale near the effect, for seeds_needed
    return Interval(math.exp(log_ratio) - 1.0, math.exp(log_ratio - half) - 1.0,
                    math.exp(log_ratio + half) - 1.0, n, se * math.sqrt(n) * ma / mb, level, df)


def paired_interval(a, b, relative=False, level=0.95):
    """Two conditions run on the same seeds (seed s: the same placement and division seed in
    both), a[k] and b[k] from seed k: the t interval of the mean per-seed difference a - b, or
    with `relative` of the mean per-seed log ratio mapped back to a relative effect
    exp(mean log(a / b)) - 1 (a geometric-mean ratio, positive measures only). The pairing
    removes the spread the seeds share; independent seed sets need difference_interval or
    relative_interval instead."""
    a, b = _values(a, "paired_interval a"), _values(b, "paired_interval b")
    if a.size != b.size:
        raise ValueError(f"paired_interval: {a.size} against {b.size} values: pairs need one of each per seed")
    if relative:
        if not (np.all(a > 0) and np.all(b > 0)):
            raise ValueError("paired_interval: a relative effect needs positive values")
        d = np.log(a / b)
    else:
        d = a - b
    iv = mean_interval(d, level)
    if not relative:
        return iv
    return Interval(math.exp(iv.effect) - 1.0, math.exp(iv.lo) - 1.0, math.exp(iv.hi) - 1.0, iv.n,
                    iv.spread * math.exp(iv.effect), level, iv.df)


def verdict(interval, threshold, side):
    """The rule: the claim holds when the effect lies `side` ("above" or "below") of
    `threshold`."""
    if side == "above":
        if interval.lo > threshold:
            return "reproduced"
        if interval.hi < threshold:
            return "not reproduced"
    elif side == "below":
        if interval.hi < threshold:
            return "reproduced"
        if interval.lo > threshold:
            return "not reproduced"
    else:
        raise ValueError(f"side must be 'above' or 'below', not {side!r}")
    return "inconclusive"


def seeds_needed(interval, threshold, limit=1000):
    """The smallest number of seeds (per condition) whose interval, with the same spread and
    effect, would clear `threshold`: infinity when the effect sits on it, or beyond
    `limit`."""
    gap = abs(interval.effect - threshold)
    if gap == 0.0:
        return math.inf
    if interval.spread == 0.0:
        return 2
    for n in range(2, limit + 1):
        if stats.t.ppf(0.5 + interval.level / 2, n - 1) * interval.spread / math.sqrt(n) < gap:
            return n
    return math.inf


EQUIVALENCE = ("equivalent", "not equivalent", "undecided")


def equivalence(a, b, margin, relative=False, level=0.90, paired=False):
    """Two settings' seeds compared within a margin (two one-sided tests at (1 - level) / 2
    each): the difference mean(a) - mean(b), or with `relative` mean(a) / mean(b) - 1, with
    its `level` interval; "equivalent" when the interval lies inside (-margin, margin), "not
    equivalent" when it lies wholly outside it, "undecided" otherwise. "Inside the noise" is
    not equivalence: a small set of seeds is undecided, not equivalent. With `paired`, a[k] and
    b[k] come from the same seed and the interval is paired_interval's."""
    if not margin > 0.0:
        raise ValueError(f"equivalence: margin must be positive, got {margin}")
    if paired:
        # a[k] and b[k] from the same seed (paired_interval)
        iv = paired_interval(a, b, relative, level)
    else:
        iv = relative_interval(a, b, level) if relative else difference_interval(a, b, level)
    if -margin < iv.lo and iv.hi < margin:
        result = EQUIVALENCE[0]
    elif iv.lo >= margin or iv.hi <= -margin:
        result = EQUIVALENCE[1]
    else:
        result = EQUIVALENCE[2]
    return {"effect": iv.effect, "lo": iv.lo, "hi": iv.hi, "seeds": iv.n, "level": level,
            "margin": margin, "verdict": result}


def control_ok(control_verdict):
    """A claim's test is trusted only when its control, a case where the claim must fail,
    comes out "not reproduced"; "reproduced" there means the test is broken, "inconclusive"
    that it lacks the power to tell."""
    return control_verdict == "not reproduced"


def decide(values, threshold, side, control=None, reference=None, control_reference=None,
           level=0.95, relative=False, paired=False):
    """One claim: the verdict over `values` (one per seed), or over values minus
    `reference` (a second condition's seeds; with `relative`, mean(values) / mean(reference)
    - 1) when given, and the same rule on the control's seeds. With `paired`, values and
    reference are aligned by seed and compared by paired_interval. Returns a dict ready for
    a report's JSON summary."""
    def interval(v, ref):
        if ref is None:
            return mean_interval(v, level)
        if paired:
            return paired_interval(v, ref, relative, level)
        return relative_interval(v, ref, level) if relative else difference_interval(v, ref, level)

    effect = interval(values, reference)
    out = {"seeds": effect.n, "effect": effect.effect, "lo": effect.lo, "hi": effect.hi,
           "level": level, "threshold": threshold, "side": side,
           "verdict": verdict(effect, threshold, side)}
    if out["verdict"] == "inconclusive":
        out["seeds_needed"] = seeds_needed(effect, threshold)
    if control is not None:
        c = interval(control, control_reference)
        out["control"] = {"seeds": c.n, "effect": c.effect, "lo": c.lo, "hi": c.hi,
                          "verdict": verdict(c, threshold, side)}
        out["control_ok"] = control_ok(out["control"]["verdict"])
    return out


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


def read_stopped(path):
    """{(ensemble, seed): {"step", "error"}} from a CSV of measures.py --stopped."""
    with open(path) as f:
        return {(r["ensemble"], int(r["seed"])): {"step": int(r["step"]), "error": r["error"]}
                for r in csv.DictReader(f)}


def seeds_from(table, seeds, ensemble, first, last=None):
    """The ensemble's measures restricted to seeds >= first (and <= last, when given):
    ({measure: values}, seeds)."""
    keep = [k for k, s in enumerate(seeds[ensemble]) if s >= first and (last is None or s <= int(last))]
    return {m: [v[k] for k in keep] for m, v in table[ensemble].items()}, [seeds[ensemble][k] for k in keep]


def seed_spans(seeds):
    """Consecutive runs of the sorted `seeds`, as (first, last) pairs."""
    out = []
    for s in seeds:
        if out and s == out[-1][1] + 1:
            out[-1] = (out[-1][0], s)
        else:
            out.append((s, s))
    return out


def seeds_text(seeds):
    """`seeds` (sorted) in words: "seed 12", "seeds 13-22", "seeds 13-15, 18"."""
    parts = [f"{a}" if a == b else f"{a}-{b}" for a, b in seed_spans(seeds)]
    return ("seed " if len(seeds) == 1 else "seeds ") + ", ".join(parts)


def ensemble_name(condition, size):
    """A rules file's condition (SCENE-muMU[-soft|-stiff][-KEYVALUE][-FIDELITY]) as the ensemble of
    one size, the folder name tools/report/ensemble.py gives it: friction-mu0 ->
    friction-paper-mu0."""
    scene, _, rest = condition.partition("-")
    return f"{scene}-{size}" + (f"-{rest}" if rest else "")


def load_rules(path):
    """A rules file of examples/verdicts/ as a dict. A file with "extends": "BASE.json" (next
    to it) is the base's claims, measures and controls unchanged, with its own top-level keys
    (about, seeds, title, ...) in place of the base's and, under "claims", per claim id the
    fields it sets (e.g. the seeds a size registers): a registration of another size cannot
    then change a claim's rule by accident. Every id it names must be a claim of the base or
    one of its "new_claims": whole claims with ids of their own, added after the base's (a
    changed rule is a new claim)."""
    path = Path(path)
    rules = json.loads(path.read_text())
    if "extends" not in rules:
        return rules
    base = load_rules(path.parent / rules["extends"])
    changed = sorted(k for k in rules if k not in EXTENSION_KEYS and k in base and rules[k] != base[k])
    if changed:
        raise SystemExit(f"{path}: an extending file may not change {', '.join(changed)} of "
                         f"{rules['extends']}: that would change every claim's rule")
    for size, span in rules.get("seeds", {}).items():
        if size in base.get("seeds", {}) and base["seeds"][size] != span:
            raise SystemExit(f"{path}: the seeds of the {size} size are registered in {rules['extends']} "
                             "already; a claim's own seeds are the way to set them")
    changes = rules.get("claims", {})
    if "claims" not in base:
        # a file of other rules (presets-v2.json): its top-level keys replaced, nothing else
        if changes or rules.get("new_claims"):
            raise SystemExit(f"{path}: {rules['extends']} has no claims to set or add to")
        return {**base, **{k: v for k, v in rules.items() if k != "claims"}}
    if not isinstance(changes, dict):
        raise SystemExit(f"{path}: an extending rules file's claims are a mapping of claim id to "
                         "the fields it sets, not a list")
    added = rules.get("new_claims", [])
    clash = sorted({c["id"] for c in added} & {c["id"] for c in base["claims"]})
    if clash or len({c["id"] for c in added}) != len(added):
        raise SystemExit(f"{path}: new_claims {', '.join(clash) or '(a repeated id)'}: a new claim "
                         f"needs an id of its own, not one of {rules['extends']} or another new claim")
    ids = [c["id"] for c in base["claims"]] + [c["id"] for c in added]
    unknown = sorted(set(changes) - set(ids))
    if unknown:
        raise SystemExit(f"{path}: claims {', '.join(unknown)} are not claims of {rules['extends']}")
    for cid, fields in changes.items():
        touched = sorted(set(fields) - ALLOWED_CHANGES)
        if touched:
            raise SystemExit(f"{path}: claim {cid}: an extending file sets only "
                             f"{', '.join(sorted(ALLOWED_CHANGES))}, not {', '.join(touched)}: a "
                             "changed rule is a new claim with its own id")
    out = {**base, **{k: v for k, v in rules.items() if k not in ("claims", "new_claims")}}
    out["claims"] = [{**c, **changes.get(c["id"], {})} for c in base["claims"] + added]
    return out


# what a registration that extends a rules file may set per claim: its seeds, and why
ALLOWED_CHANGES = {"seeds", "why_seeds"}
# how a registration's why_seeds ends when the design check found the claim no test at its
# seeds (it cannot decide, or its control cannot fail, with 80% power at the pilot's effect)
NO_TEST = ": no test"
# and of the file: its own text, the rule its seeds come from, what that rule was applied to,
# the runs' variables, seeds of a size the base has none of (checked), and its claims' fields;
# any other key of the base (level, definitions, ...) stays the base's
EXTENSION_KEYS = {"extends", "about", "title", "fixed", "seed_rule", "pilot", "runs", "seeds", "claims",
                  "new_claims"}
# the controls that run a condition of their own: another condition in the claim's place
# ("condition"), or the claim's condition's twin, the same placements with another division
# stream (ensemble.py --stream), compared with it seed by seed ("twin")
CONDITION_CONTROLS = ("condition", "twin")


def preset_span(presets, size):
    """The seeds a presets rules file registers at `size`, (first, last), last None when it
    registers none: its "seeds": {SIZE: [first, last]} (a registration that extends it),
    else its first_seed / last_seed."""
    sized = presets.get("seeds", {}).get(size)
    if sized:
        return int(sized[0]), int(sized[1])
    last = presets.get("last_seed")
    return int(presets.get("first_seed", 1)), (None if last is None else int(last))


def registered_seeds(claim, rules, size):
    """The claim's registered seeds at `size`, (first, last), last None when none are
    registered: the claim's own "seeds": {SIZE: [first, last]}, else its first_seed /
    last_seed (rules.json, rules-v2.json: any size), else the file's "seeds": {SIZE: ...},
    else every seed from 1."""
    own = claim.get("seeds", {}).get(size)
    if own is not None:
        return int(own[0]), int(own[1])
    file_seeds = rules.get("seeds", {}).get(size)
    first = int(claim.get("first_seed", file_seeds[0] if file_seeds else 1))
    last = claim.get("last_seed", file_seeds[1] if file_seeds else None)
    return first, (None if last is None else int(last))


def report_inputs(argv, doc, root, rules_name, json_name, page_name):
    """The command line the reports of examples/verdicts/ share (--size, --rules, --data,
    --json, --page; the defaults in ROOT/examples/verdicts, SIZE filled in): returns a dict
    with the size, the rules read, the measures table and seeds (read_measures), the paths
    to write, and rules/data as the summary names them (relative to `root`)."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", choices=("quick", "paper"), default="quick")
    ap.add_argument("--rules")
    ap.add_argument("--data")
    ap.add_argument("--json")
    ap.add_argument("--page")
    ap.add_argument("--stopped", help="the runs that stopped before their end (measures.py "
                    "--stopped): named where a registered seed is missing")
    args = ap.parse_args(argv)
    root = Path(root)
    folder = root / "examples" / "verdicts"
    rules = Path(args.rules or folder / rules_name)
    data = Path(args.data or folder / f"{args.size}.csv")
    table, seeds = read_measures(data)

    def named(p):
        p = Path(p).resolve()
        return str(p.relative_to(root)) if p.is_relative_to(root) else str(p)
    return {"size": args.size, "rules": load_rules(rules), "table": table, "seeds": seeds,
            "rules_name": named(rules), "data_name": named(data),
            "stopped": read_stopped(args.stopped) if args.stopped else {},
            "stopped_name": named(args.stopped) if args.stopped else None,
            "json": Path(args.json or folder / json_name.format(size=args.size)),
            "page": Path(args.page or folder / page_name.format(size=args.size))}

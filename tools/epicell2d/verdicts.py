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

The rule, per claim: the claim holds on one side of a threshold. The verdict is
"reproduced" when the whole interval lies on the paper's side, "not reproduced" when it
lies wholly on the other side, and "inconclusive" when it straddles the threshold;
seeds_needed then estimates how many seeds would decide it (the same spread assumed).
A test is trusted only after it has come out "not reproduced" on a control, a case where
the claim must fail (control_ok).
"""
import math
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


def control_ok(control_verdict):
    """A claim's test is trusted only when its control, a case where the claim must fail,
    comes out "not reproduced"; "reproduced" there means the test is broken, "inconclusive"
    that it lacks the power to tell."""
    return control_verdict == "not reproduced"


def decide(values, threshold, side, control=None, reference=None, control_reference=None,
           level=0.95, relative=False):
    """One claim: the verdict over `values` (one per seed), or over values minus
    `reference` (a second condition's seeds; with `relative`, mean(values) / mean(reference)
    - 1) when given, and the same rule on the control's seeds. Returns a dict ready for a
    report's JSON summary."""
    def interval(v, ref):
        if ref is None:
            return mean_interval(v, level)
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

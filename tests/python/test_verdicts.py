# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""epicell2d.verdicts on synthetic ensembles whose true effects are known: the intervals
cover the truth as often as they claim, the rule says "reproduced" only on the paper's side
of the threshold, "inconclusive" near it with the seeds that would decide it, and a control
with no effect comes out "not reproduced"."""
import math

import numpy as np
import pytest

from epicell2d import verdicts


def test_intervals_cover_the_true_effect_as_often_as_they_claim():
    rng = np.random.default_rng(20261223)
    trials = 4000
    hits = two = 0
    for _ in range(trials):
        i = verdicts.mean_interval(rng.normal(3.0, 2.0, 5))
        hits += i.lo <= 3.0 <= i.hi
        d = verdicts.difference_interval(rng.normal(1.0, 1.0, 5), rng.normal(0.0, 3.0, 7))
        two += d.lo <= 1.0 <= d.hi
    # 95% intervals: binomial sd of the coverage over 4000 trials is 0.0034
    assert 0.935 < hits / trials < 0.965, hits / trials
    assert 0.935 < two / trials < 0.965, two / trials
    # the relative effect of two positive measures (cell counts): 200 against 160, +25%
    rel = sum(
        (lambda r: r.lo <= 0.25 <= r.hi)(verdicts.relative_interval(rng.normal(200.0, 20.0, 6),
                                                                    rng.normal(160.0, 20.0, 6)))
        for _ in range(trials))
    assert 0.93 < rel / trials < 0.97, rel / trials


def test_the_rule_follows_the_interval_and_the_paper_s_side():
    i = verdicts.Interval(effect=2.0, lo=1.0, hi=3.0, n=5, spread=1.0, level=0.95, df=4)
    assert verdicts.verdict(i, 0.5, "above") == "reproduced"
    assert verdicts.verdict(i, 3.5, "above") == "not reproduced"
    assert verdicts.verdict(i, 2.0, "above") == "inconclusive"
    assert verdicts.verdict(i, 3.5, "below") == "reproduced"
    assert verdicts.verdict(i, 0.5, "below") == "not reproduced"
    with pytest.raises(ValueError, match="side"):
        verdicts.verdict(i, 0.0, "greater")
    with pytest.raises(ValueError, match="at least 2 seeds"):
        verdicts.mean_interval([1.0])


def test_a_real_effect_is_found_and_its_control_fails():
    """A claim "soft cells outgrow stiff ones by more than 10%": 6 seeds of a true 40%
    excess with 10% seed-to-seed noise; the control (types swapped) has the opposite."""
    rng = np.random.default_rng(7)
    real = rng.normal(0.40, 0.10, 6)
    swapped = rng.normal(-0.40, 0.10, 6)
    out = verdicts.decide(real, 0.10, "above", control=swapped)
    assert out["verdict"] == "reproduced" and out["control"]["verdict"] == "not reproduced"
    assert out["control_ok"] and out["seeds"] == 6
    # a broken test (its threshold below anything the control can give) passes its
    # control too, and is flagged as broken
    broken = verdicts.decide(real, -1.0, "above", control=swapped)
    assert broken["control"]["verdict"] == "reproduced" and not broken["control_ok"]


def test_an_effect_near_its_threshold_is_inconclusive_with_the_seeds_that_would_decide_it():
    rng = np.random.default_rng(11)
    values = rng.normal(0.15, 0.10, 3)           # true effect 0.15, threshold 0.10
    out = verdicts.decide(values, 0.10, "above")
    assert out["verdict"] == "inconclusive"
    n = out["seeds_needed"]
    assert 3 < n < 1000
    # with that many seeds, the same effect and spread clear the threshold
    i = verdicts.mean_interval(values)
    half = verdicts.stats.t.ppf(0.975, n - 1) * i.spread / math.sqrt(n)
    assert half < abs(i.effect - 0.10)
    assert verdicts.seeds_needed(i._replace(effect=0.10), 0.10) == math.inf


def test_a_difference_of_conditions_is_decided_over_both_sets_of_seeds():
    """"The tumour grows faster at mu = 0 than at mu = 200": one pair of runs (135 against
    117 soft cells) is no test; the same gap over the seed-to-seed spread of the project's
    own mu = 0 seeds (135, 153, 159) is inconclusive with 3 seeds each and decided with
    more."""
    with pytest.raises(ValueError, match="at least 2 seeds"):
        verdicts.decide([135.0], 0.0, "above", reference=[117.0])
    spread = np.array([-12.0, 6.0, 12.0, -6.0, 0.0, 9.0, -9.0, 3.0, -3.0])
    few = verdicts.decide(147.0 + spread[:3], 0.0, "above", reference=129.0 + spread[:3][::-1])
    assert few["verdict"] == "inconclusive" and few["seeds_needed"] > 3
    many = verdicts.decide(147.0 + spread, 0.0, "above", reference=129.0 + spread[::-1])
    assert many["verdict"] == "reproduced" and many["effect"] == pytest.approx(18.0)
    same = verdicts.decide(147.0 + spread, 0.0, "above", reference=147.0 + spread)
    assert same["effect"] == 0.0 and same["verdict"] == "inconclusive"


def test_equivalence_needs_a_tight_interval_inside_the_margin():
    rng = np.random.default_rng(11)
    a = 100 + rng.normal(0, 1, 8)
    b = 100 + rng.normal(0, 1, 8)
    assert verdicts.equivalence(a, b, 0.05, relative=True)["verdict"] == "equivalent"
    # a 20% bias is flagged
    assert verdicts.equivalence(1.2 * a, b, 0.05, relative=True)["verdict"] == "not equivalent"
    # two seeds each of a noisy measure: no verdict either way ("inside the noise" is not
    # equivalence)
    noisy = verdicts.equivalence(100 + rng.normal(0, 10, 2), 100 + rng.normal(0, 10, 2), 0.05, relative=True)
    assert noisy["verdict"] == "undecided"
    d = verdicts.equivalence([0.030, 0.031, 0.029], [0.030, 0.0305, 0.0295], 0.005)
    assert d["verdict"] == "equivalent" and abs(d["effect"]) < 1e-3
    with pytest.raises(ValueError):
        verdicts.equivalence(a, b, 0.0)


def test_paired_interval_removes_the_spread_the_seeds_share():
    rng = np.random.default_rng(12)
    shared = rng.normal(0, 20, 10)               # each seed's placement moves both conditions
    a = 900 + shared + rng.normal(0, 2, 10)
    b = 890 + shared + rng.normal(0, 2, 10)
    paired = verdicts.paired_interval(a, b)
    welch = verdicts.difference_interval(a, b)
    assert paired.lo > 0 and welch.lo < 0 < welch.hi, "only the pairing resolves the 10-cell effect"
    assert abs(paired.effect - (a - b).mean()) < 1e-12
    rel = verdicts.paired_interval(a, b, relative=True)
    assert abs(rel.effect - (np.exp(np.mean(np.log(a / b))) - 1)) < 1e-12 and rel.lo < rel.effect < rel.hi
    # the per-seed differences' own t interval, by hand
    d = a - b
    half = 2.2621571627409915 * d.std(ddof=1) / np.sqrt(10)      # t(0.975, 9)
    assert abs(paired.hi - paired.lo - 2 * half) < 1e-9
    with pytest.raises(ValueError):
        verdicts.paired_interval(a, b[:9])


def test_seed_spans_group_consecutive_seeds_and_name_them_in_words():
    assert verdicts.seed_spans([13, 14, 15, 18, 20, 21]) == [(13, 15), (18, 18), (20, 21)]
    assert verdicts.seed_spans([]) == []
    assert verdicts.seeds_text([12]) == "seed 12"
    assert verdicts.seeds_text(list(range(13, 23))) == "seeds 13-22"
    assert verdicts.seeds_text([13, 14, 15, 18]) == "seeds 13-15, 18"

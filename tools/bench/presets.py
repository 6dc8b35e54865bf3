#!/usr/bin/env python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Which cheaper method settings leave the paper's answers unchanged, judged over several
seeds by a permutation test. A benchmark-style script (prints a table, writes a CSV and a
chart), not a test:

    PYTHONPATH=tools /usr/bin/python3 tools/bench/presets.py [--scene mixture|tumour]
        [--cycles C] [--ranks 2] [--ref-seeds 6] [--seeds 3] [--only LABEL ...]

fidelity.py compares one run of each setting with one run of the finest setting, against a
floor taken from three seeds of the finest: a single run's distance scatters as much as the
floor, so a setting lands inside or outside it by chance. Here every setting runs with K
division seeds (2020, 2021, ...) and the finest setting (dt = 0.0025 us, checks every
0.5 us) with M seeds. For each measure the setting's K runs are pooled against the M
reference runs:

  count   largest relative gap between the mean living-cell curves (over the reference's
          frame times)
  areas   Kolmogorov-Smirnov statistic between the pooled living-cell areas at the end
  forces  the same for the pooled contact forces |F_ab| at the end
  soft    (tumour) the relative gap between the mean numbers of living soft cells at the end

and the statistic is compared with its exact permutation distribution: every way of
choosing K of the K + M runs as "the setting" (C(9, 3) = 84 for K = 3, M = 6). Runs, not
contacts, are permuted, so the correlation between the cells and contacts of one run is
respected. p is the share of relabellings whose statistic is at least the observed one; a
setting is "inside the noise" when p >= 0.05 for every measure. A setting with a real
bias has small p on its measure; the power of the test is shown by settings known to be
biased (checks every 10 us leave big cells). Cost is the mean loop time per division
cycle over the setting's K runs, as a ratio to the default's, all runs of one invocation.
Runs are cached in --cache by their inputs (shared with fidelity.py's cache format).
"""
import argparse
import csv
import itertools
import json
import sys
from pathlib import Path

import numpy as np
from scipy import stats as sps

from epicell2d import bench
from fidelity import REFERENCE, cached_run, save_chart

ROOT = Path(__file__).resolve().parents[2]

# (label, changes to fidelity.DEFAULT); the default itself and a setting of known bias
# come first
SETTINGS = [
    ("default", {}),
    ("check 10 us", {"check": 10.0}),
    ("dt 0.01 (fast)", {"dt": 0.01}),
    ("dt 0.015", {"dt": 0.015}),
    ("dt 0.02", {"dt": 0.02}),
    ("dt 0.015 self no", {"dt": 0.015, "self": "no"}),
    ("dt 0.01 N 64", {"dt": 0.01, "beads": 64}),
    ("dt 0.015 skin 0.5", {"dt": 0.015, "skin": 0.5}),
    ("rebuild check every 5", {"rebuild": 5}),
    ("rebuild check every 10", {"rebuild": 10}),
    ("dt 0.02 rebuild 5", {"dt": 0.02, "rebuild": 5}),
    ("N 40, ranges ~ l0", {"beads": 40, "ranges": True}),
]
MEASURES = ("count", "areas", "forces")
SOFT = 2   # the soft cells' atom type (potentials/epicell2d.params: stiff soft)


def mean_curve(runs, times):
    return np.mean([np.interp(times, r["time"], r["living"]) for r in runs], axis=0)


def soft_cells(runs):
    return float(np.mean([np.count_nonzero(np.asarray(r["types"]) == SOFT) for r in runs]))


def statistics(a, b, times, measures):
    """The statistics between two groups of runs."""
    keep = times > 0
    ca, cb = mean_curve(a, times)[keep], mean_curve(b, times)[keep]
    pool = lambda runs, key: np.concatenate([r[key] for r in runs])
    out = {"count": float(np.max(np.abs(ca - cb) / cb)),
           "areas": float(sps.ks_2samp(pool(a, "areas"), pool(b, "areas")).statistic),
           "forces": float(sps.ks_2samp(pool(a, "forces"), pool(b, "forces")).statistic)}
    if "soft" in measures:
        out["soft"] = abs(soft_cells(a) - soft_cells(b)) / soft_cells(b)
    return out


def permutation_test(runs, refs, measures):
    """Observed statistics of runs against refs, and for each measure the p value over all
    relabellings of the pooled runs into groups of len(runs) and len(refs), and the 95th
    percentile of the permutation distribution."""
    times = np.asarray(refs[0]["time"])
    observed = statistics(runs, refs, times, measures)
    everyone = list(runs) + list(refs)
    k = len(runs)
    null = {m: [] for m in measures}
    for chosen in itertools.combinations(range(len(everyone)), k):
        a = [everyone[i] for i in chosen]
        b = [everyone[i] for i in range(len(everyone)) if i not in chosen]
        s = statistics(a, b, times, measures)
        for m in measures:
            null[m].append(s[m])
    p = {m: float(np.mean(np.asarray(null[m]) >= observed[m] - 1e-12)) for m in measures}
    q95 = {m: float(np.quantile(null[m], 0.95)) for m in measures}
    return observed, p, q95


def chart(rows, measures, scene, reference, cycles, ranks, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    titles = {"count": "living cells against time: gap of the mean curves",
              "areas": "areas at the end: KS, pooled runs",
              "forces": "contact forces at the end: KS, pooled runs",
              "soft": "soft cells at the end: relative gap of the means"}
    fig, axes = plt.subplots(1, len(measures), figsize=(5 * len(measures), 4.8))
    for ax, m in zip(axes, measures):
        # the scale of the noise bands and of the settings inside them; a setting far
        # outside is drawn at the top edge with its value in the label
        near = [r for r in rows if r[f"p_{m}"] >= 0.05] or rows
        top = 1.4 * max(max(r[f"q95_{m}"], r[m]) for r in near)
        for n, r in enumerate(rows):
            inside = r[f"p_{m}"] >= 0.05
            off = r[m] > top
            y = 0.96 * top if off else r[m]
            ax.scatter(r["speedup"], y, color="tab:blue" if inside else "tab:red", zorder=3,
                       marker="^" if off else "o" if r["inside"] else "x", s=40)
            ax.plot([r["speedup"]] * 2, [0, min(r[f"q95_{m}"], top)], color="0.75", lw=5,
                    zorder=1, solid_capstyle="butt")
            text = f"{r['label']} (p {r[f'p_{m}']:.2f}" + (f", {r[m]:.3f} off scale)" if off else ")")
            ax.annotate(text, (r["speedup"], y), fontsize=6,
                        xytext=(3, -10 if off else 3 + 8 * (n % 3)), textcoords="offset points")
        ax.set_ylim(0, top)
        ax.set_title(titles[m], fontsize=9)
        ax.axvline(3.0, color="tab:green", ls=":", lw=1)
        ax.set_xlabel(f"speed-up over the default ({ranks} ranks, loop time per cycle)")
    axes[0].plot([], [], color="0.75", lw=5, label="95% of the permutation distribution (noise)")
    axes[0].scatter([], [], color="tab:blue", label="p >= 0.05 on this measure")
    axes[0].scatter([], [], color="tab:red", label="p < 0.05")
    axes[0].scatter([], [], color="k", marker="x", label="x: outside the noise on some measure")
    axes[0].plot([], [], color="tab:green", ls=":", label="3x (the speed issue's goal)")
    save_chart(fig, axes, f"{scene}, {cycles:g} division cycles: each setting's seeds pooled "
               f"against the {reference} setting's, with a permutation test "
               "(tools/bench/presets.py)", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scene", choices=("mixture", "tumour"), default="mixture")
    ap.add_argument("--cycles", type=float, default=4.0)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--size", choices=("quick", "paper"), default="quick")
    ap.add_argument("--reference", choices=("finest", "default"), default="finest",
                    help="the runs every setting is judged against: the finest setting, or "
                         "(cheaper at the paper size) the default")
    ap.add_argument("--ref-seeds", type=int, default=6)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--only", nargs="*", help="labels of SETTINGS to run (default: all)")
    ap.add_argument("--out", default=str(ROOT / "examples" / "charts"))
    ap.add_argument("--cache", default="/tmp/epicell-presets-cache",
                    help="folder of finished runs to reuse ('' for none)")
    a = ap.parse_args()
    lmp, plugin = bench.lammps_and_plugin()
    seeds = [2020 + i for i in range(max(a.ref_seeds, a.seeds))]
    # the tumour's claim is about its soft cells: their number at the end is a measure there
    measures = MEASURES + (("soft",) if a.scene == "tumour" else ())
    need = ("types",) if "soft" in measures else ()

    def group(label, setting, n):
        runs = []
        for s in seeds[:n]:
            r = cached_run(a.cache, lmp, plugin, a.scene, dict(setting, seed=s), a.cycles, a.ranks,
                           a.size, need)
            if r["failed"]:
                print(f"{label:20s} seed {s} FAILED: {r['why']}", flush=True)
                return None
            print(f"{label:20s} seed {s} {r['s_per_cycle']:7.1f} s/cycle, "
                  f"{int(r['living'][-1])} living cells", flush=True)
            runs.append(r)
        return runs

    reference = REFERENCE if a.reference == "finest" else {}
    refs = group("reference", reference, a.ref_seeds)
    if refs is None:
        sys.exit("the reference failed")
    chosen = [(l, s) for l, s in SETTINGS if not a.only or l in a.only or l == "default"]
    groups = {label: group(label, s, a.seeds) for label, s in chosen}
    cost = lambda runs: float(np.mean([r["s_per_cycle"] for r in runs]))
    base = cost(groups["default"])
    rows = []
    # the reference against itself: its first K seeds against the other M - K
    half = a.ref_seeds // 2
    checks = [("reference split", reference, refs[:half], refs[half:])]
    checks += [(label, s, groups[label], refs) for label, s in chosen
               if groups[label] and (s or a.reference == "finest")]
    for label, setting, runs, against in checks:
        observed, p, q95 = permutation_test(runs, against, measures)
        row = {"scene": a.scene, "size": a.size, "reference": a.reference, "cycles": a.cycles,
               "ranks": a.ranks, "label": label, "setting": json.dumps(setting), "runs": len(runs), "against": len(against),
               "s_per_cycle": round(cost(runs), 2), "speedup": round(base / cost(runs), 2),
               "living": round(float(np.mean([r["living"][-1] for r in runs])), 1),
               # builds LAMMPS found an atom past half the skin at: interactions may be missed
               "dangerous_builds": "" if any(r.get("dangerous_builds") is None for r in runs)
               else sum(r["dangerous_builds"] for r in runs)}
        for m in measures:
            row[m] = round(observed[m], 4)
            row[f"p_{m}"] = round(p[m], 3)
            row[f"q95_{m}"] = round(q95[m], 4)
        row["inside"] = all(p[m] >= 0.05 for m in measures)
        rows.append(row)
    failed = [label for label, _ in chosen if groups[label] is None]
    print(f"\n{a.size} {a.scene}: {a.seeds} seeds per setting against {a.ref_seeds} of the "
          f"{a.reference} setting (the reference split: {half} against {a.ref_seeds - half})")
    print(f"{'setting':20s} {'x default':>9s} " + " ".join(f"{m:>15s}" for m in measures)
          + "  inside")
    for row in rows:
        cells = " ".join(f"{row[m]:6.3f} (p {row[f'p_{m}']:.2f})" for m in measures)
        print(f"{row['label']:20s} {row['speedup']:9.2f} {cells}  {row['inside']}")
    for label in failed:
        print(f"{label:20s} failed")
    stem = Path(a.out) / (f"presets-{a.scene}" + ("" if a.size == "quick" else f"-{a.size}")
                          + ("" if a.ranks == 2 else f"-{a.ranks}rank"))
    with open(f"{stem}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {stem}.csv")
    chart(rows[1:], measures, f"{a.size} {a.scene}", a.reference, a.cycles, a.ranks, f"{stem}.png")


if __name__ == "__main__":
    main()

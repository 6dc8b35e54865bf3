# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The scale benchmark's chart (tools/bench/scale.py): cost, memory and special steps per
size, scaling and communication."""
import math

import numpy as np

from scale_tissue import BYTES_PER_GHOST, end_beads, GOALS, N_BEADS, SECTIONS

# ---------------------------------------------------------------------------------------
# chart

def chart(rows, comm_rows, png, mu, note):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = dict(zip(SECTIONS, ["#4878d0", "#ee854a", "#6acc64", "#d65f5f", "#956cb4", "#8c613c", "#a0a0a0"]))
    fig, ax = plt.subplots(2, 3, figsize=(17, 10.5))
    sizes = [r for r in rows if r["kind"] == "size"]
    cells_ = [r["cells"] for r in sizes]
    labels = [f"{c:,}\ncells" for c in cells_]
    xs = np.arange(len(sizes))

    a = ax[0, 0]
    bottom = np.zeros(len(sizes))
    for k in SECTIONS:
        v = np.array([r["ns_per_bead_step"] * r[f"{k}_pct"] / 100 for r in sizes])
        a.bar(xs, v, 0.6, bottom=bottom, color=colours[k], label=k)
        bottom += v
    for x, r in zip(xs, sizes):
        a.text(x, r["ns_per_bead_step"] * 1.01, f"{r['ns_per_bead_step']:.0f}", ha="center", va="bottom")
    sorts = [r for r in rows if r["kind"] == "sort"]
    for k, setting in enumerate(sorted({r["sort"] for r in sorts}, key=lambda v: (v != "default", v))):
        pts = [(list(cells_).index(min(cells_, key=lambda c: abs(c - r["cells"]))), r["ns_per_bead_step"])
               for r in sorts if r["sort"] == setting]
        a.plot([p[0] + 0.38 for p in pts], [p[1] for p in pts], ["x", "D", "v", "^", "s"][k % 5], color="k",
               mfc="none", ms=7, ls="none", label="sort study: " +
               ("default bins" if setting == "default" else f"sort {setting}"))
    refs = [r for r in rows if r["kind"] == "reference"]
    for styles, marker, name in (("epicell", "o", "the model"),
                                 ("lammps", "s", "LAMMPS's own styles, same beads")):
        mine = [r for r in refs if r["styles"] == styles]
        if not mine:
            continue
        best = {}
        for r in mine:
            x = list(cells_).index(min(cells_, key=lambda c: abs(c - r["cells"])))
            best[x] = min(best.get(x, math.inf), r["ns_per_bead_step"])
        rounds = len({r["round"] for r in mine})
        xs_ = sorted(best)
        a.plot([x - 0.38 for x in xs_], [best[x] for x in xs_], marker + "--", color="k", mfc="white", ms=6,
               lw=0.8, label=f"reference study: {name} (best of {rounds}; "
                              f"{best[xs_[-1]] / best[xs_[0]]:.2f}x)")
    if sizes:
        ref = sizes[0]["ns_per_bead_step"]
        a.axhspan(ref * (1 - GOALS["linear"]), ref * (1 + GOALS["linear"]), color="k", alpha=0.08,
                  label="goal: within 10% of 10^3")
    a.set_xticks(xs, labels)
    a.set_ylim(0, 1.45 * max([r["ns_per_bead_step"] for r in sizes] + [r["ns_per_bead_step"] for r in sorts]
                             + [r["ns_per_bead_step"] for r in refs]))
    a.set_ylabel("ns per bead-step, 1 rank")
    a.set_title("Cost per bead-step, stacked by LAMMPS's timing sections")
    handles, names = a.get_legend_handles_labels()
    studies = ("sort study", "reference study")
    first = [k for k, n in enumerate(names) if not n.startswith(studies)]
    later = [k for k, n in enumerate(names) if n.startswith(studies)]
    a.add_artist(a.legend([handles[k] for k in first], [names[k] for k in first], fontsize=7.5, ncol=4,
                          loc="upper left"))
    if later:
        a.legend([handles[k] for k in later], [names[k] for k in later], fontsize=6.5, ncol=2,
                 loc="upper center", bbox_to_anchor=(0.5, -0.13))

    a = ax[0, 1]
    a.plot(cells_, [r["mem_lammps_B_per_bead"] for r in sizes], "o-", label="LAMMPS estimate (per rank)")
    a.plot(cells_, [r["rss_B_per_bead"] for r in sizes], "s-", label="peak RSS of the process")
    if len(sizes) > 1:
        m = [(sizes[i]["rss_MB"] - sizes[0]["rss_MB"]) * 1048576 / (end_beads(sizes[i]) - end_beads(sizes[0]))
             for i in range(1, len(sizes))]
        a.plot(cells_[1:], m, "^--", label="peak RSS, marginal (over 10^3)")
    a.axhline(GOALS["bytes_per_bead"], color="r", ls=":", label="goal: 1 kB per bead")
    a.set_xscale("log")
    a.set_ylim(0, None)
    a.set_xlabel("cells")
    a.set_ylabel("bytes per bead")
    a.set_title("Memory per bead")
    a.legend(fontsize=8)

    a = ax[0, 2]
    bars = (("check_step_cost", "check step, no cell divides", "#a0a0a0"),
            ("division_step_cost", "check step, ~1% of cells divide", "#4878d0"),
            ("heavy_step_cost", "check step, ~10% of cells divide", "#82c6e2"),
            ("contact_step_cost", "output step, dump of compute epicell/contact", "#6acc64"),
            ("tally_step_cost", "the same summed, no dump text", "#b5e8b0"),
            ("rebuild_step_cost", "LAMMPS's forced neighbour rebuild", "#d65f5f"))
    bars = tuple(b for b in bars if all(r.get(b[0]) not in ("", None) for r in sizes))
    wid = 0.8 / len(bars)
    for k, (key, lab, col) in enumerate(bars):
        x = xs + (k - (len(bars) - 1) / 2) * wid
        v = [r[key] for r in sizes]
        a.bar(x, v, wid, color=col, label=lab)
        for xx, vv in zip(x, v):
            if np.isfinite(vv):
                a.text(xx, vv, f"{vv:.1f}", ha="center", va="bottom", fontsize=8)
    a.axhline(GOALS["division_steps"], color="#4878d0", ls="--", lw=1, label="goal, divisions: <= 3")
    a.axhline(GOALS["contact_steps"], color="#3a923a", ls="--", lw=1, label="goal, contact output: <= 1.5")
    a.axhline(1.0, color="k", lw=0.8)
    a.set_xticks(xs, labels)
    tops = [r[k] for r in sizes for k, _, _ in bars if np.isfinite(r[k])]
    a.set_ylim(0, 2.1 * max(tops + [3.2]))
    a.set_ylabel("wall time, in ordinary steps")
    a.set_title("Special steps (1 rank)")
    a.legend(fontsize=7, loc="upper left", ncol=2)

    for a, kind, title in ((ax[1, 0], "strong", "Strong scaling: speed-up"),
                           (ax[1, 1], "weak", "Weak scaling: efficiency t(1) / t(N)")):
        groups = sorted({r["cells_per_group"] for r in rows if r["kind"] == kind})
        for g in groups:
            pts = sorted((r for r in rows if r["kind"] == kind and r["cells_per_group"] == g),
                         key=lambda r: r["ranks"])
            y = [r["speedup"] if kind == "strong" else r["efficiency"] for r in pts]
            a.plot([r["ranks"] for r in pts], y, "o-",
                   label=f"{g:,} cells" + (" per rank" if kind == "weak" else ""))
        rk = np.array([1, 2, 4, 8])
        a.plot(rk, rk if kind == "strong" else np.ones(4), "k:", label="ideal")
        a.axvspan(2.5, 8.5, color="0.85", zorder=0)
        a.text(5.5, 3.3 if kind == "strong" else 1.19, "oversubscribed:\n2 cores, not meaningful",
               ha="center", va="top", fontsize=9)
        a.set_xscale("log", base=2)
        a.set_xticks(rk, [str(x) for x in rk])
        a.set_xlabel("MPI ranks")
        a.set_ylim(0, 8.5 if kind == "strong" else 1.22)
        a.set_title(title)
        a.legend(fontsize=8, loc="upper left" if kind == "strong" else "lower left")

    a = ax[1, 2]
    rho = None
    for ranks, mark in ((2, "o"), (4, "s")):
        pts = [r for r in comm_rows if r["ranks"] == ranks]
        if pts:
            a.loglog([r["beads_per_rank"] for r in pts], [r["p2p_bytes_per_step"] for r in pts], mark,
                     ms=8, label=f"measured, {ranks} ranks ({pts[0]['grid']} grid)")
            rho = pts[0]["bead_density"]
    if comm_rows and rho:
        n = np.logspace(2.8, 7, 60)
        w_ = comm_rows[0]["ghost_width"]
        g = ghost_fraction(n, rho, w_)
        a.loglog(n, BYTES_PER_GHOST[mu > 0] * g * n, "k-", lw=1,
                 label=f"model: {BYTES_PER_GHOST[mu > 0]} B x ghosts of a square\nsubdomain, "
                       f"ghost band {w_:.2f} um")
        a2 = a.twinx()
        a2.semilogx(n, 100 * g, "C3--", lw=1)
        a2.set_ylabel("ghost fraction of a square subdomain, % (dashed)", color="C3")
        a2.set_ylim(0, 50)
        for cells_total, lab in ((1e4, "10^4"), (1e5, "10^5"), (1e6, "10^6")):
            nb = cells_total * N_BEADS / 1000
            a2.plot([nb], [100 * ghost_fraction(nb, rho, w_)], "C3v")
            a2.annotate(f"{lab} cells\non 1000 ranks", (nb, 100 * ghost_fraction(nb, rho, w_)),
                        textcoords="offset points", xytext=(6, -2), fontsize=8, color="C3")
    a.set_xlabel("beads per rank")
    a.set_ylabel("bytes sent per rank per step")
    a.set_title("Communication per rank per step (point-to-point)")
    a.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2)

    fig.suptitle(f"EpiCell2D scale benchmark: confluent periodic tissue, N = 76, mu = {mu:g}, dt 0.005 us "
                 f"(tools/bench/scale.py)\n{note}", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    from epicell2d.draw import write_figure  # a 256-colour PNG
    write_figure(fig, png, dpi=110)
    plt.close(fig)


def ghost_fraction(n, rho, w):
    """Ghosts over owned beads of a square subdomain of n beads at bead density rho (per
    um^2) with a ghost band w um wide on all four sides (and corners)."""
    side = np.sqrt(np.asarray(n, float) / rho)
    return (4 * w * side + 4 * w * w) / side ** 2

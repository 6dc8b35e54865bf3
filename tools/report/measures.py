#!/usr/bin/python3
# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The measures the verdict rules name (examples/verdicts/rules.json), one value each per
run, from the run's last frame:

    PYTHONPATH=tools /usr/bin/python3 tools/report/measures.py ENSEMBLE_DIR [...] -o FILE.csv [--jobs N]

For every seed folder of each ensemble (tools/report/ensemble.py) it writes one row: the
ensemble, the seed, and each measure. The CSV is small and is committed: it is what the
verdicts are computed from (tools/report/verdicts_report.py), while the dumps stay out of
the repository.

  living        living cells at the end (fix epicell/divide's count)
  soft_living   living soft cells at the end
  stiff_living  living stiff cells at the end
  porosity      1 - (area of the living and dead cells) / (area of the beads' convex hull)
  soft_matrix   share of the living soft cells in the largest connected group of living soft
                cells, connected through contacts between them (dead cells are no bridge)
  stiff_matrix  the same for the living stiff cells
  stiff_clustering  the share of the stiff cells' contacts (between living cells) that are
                stiff-stiff, over the same share with the types shuffled among the same
                living cells, minus 1: above 0, stiff cells touch each other more than chance
  shuffled_stiff_clustering  the same with the types shuffled first (the control: its
                expectation is 0)
  stiff_force_excess  the mean per-cell contact force (compute epicell/cell's fmean) of the
                living stiff cells with contacts over that of the living soft ones, minus 1
  shuffled_force_excess  the same with the types shuffled once among those cells (the
                control: its expectation is 0)

The measures of the claims added later (rules.json's definitions say what boundary, far,
inside, rows and the last frames are):

  growth_rate   ln(N(T/2) / N(0)) / (T/2) of the living cells (1/us), from the log
  soft_growth_rate  the same of the living soft cells, from the cells dump
  area_peak     the peak (um^2): the mode of a Gaussian kernel density (5 um^2) of the living
                cells' areas above 35 um^2
  area_peak_offset  |peak / 100 um^2 - 0.9|, the peak the mode of a Gaussian kernel density
                (5 um^2) of the living cells' areas above 35 um^2
  collapsed_stiff_share  stiff cells (living or dead) of 10-30 um^2 over all cells
  tail_share    share of the contact forces F_ab beyond mean + 2 sd, last frames pooled
  gaussian_tail_share, exponential_tail_share  the same of a Gaussian (negatives redrawn)
                and of an exponential sample as large, with the forces' mean (and sd)
  orientation_row1, orientation_row2  <cos 2 theta> of the soft cells of row 1 and 2
                (theta: long axis against the normal from the nearest stiff bead), last
                frames pooled; rotated_orientation_row1/2 with each axis turned at random
  death_type_excess  dead share of the stiff cells minus that of the soft cells;
                shuffled_death_type_excess with the types shuffled among all cells
  stiff_boundary_death_excess  dead share of the stiff cells with a bead within 1 um of a
                soft cell's bead minus that of the other stiff cells; shuffled_... with those
                labels shuffled among the stiff cells
  fmean_p95, ftotal_p95  95th percentiles of the per-cell mean and sum of contact forces
                (nN), living cells with contacts
  stiff_boundary_force_excess, soft_boundary_force_excess  mean fmean of the boundary cells
                of a type over that of its far (stiff) or inside (soft) cells, minus 1;
                shuffled_... with the place labels shuffled among the same cells
  inside_over_far, far_over_inside  mean fmean of the inside soft cells over that of the
                far stiff cells, minus 1, and the reverse; shuffled_inside_over_far the mean of
                inside_over_far over 200 shuffles of the place labels (inside, far) among
                the same cells (its own generator, seeded 3000 + the run's seed, so the
                other shuffles stay as they were)
  soft_at_stiff_force_excess  mean fmean of soft cells touching a stiff cell over that of
                the other soft cells, minus 1; shuffled_... with the labels shuffled
  stiff_nn_ratio  mean distance from each living stiff cell's centroid to the nearest other
                one, over its mean with the types shuffled among the living cells;
                shuffled_stiff_nn_ratio the same for one shuffled labelling

The measures of the second rules file (examples/verdicts/rules-v2.json):

  tail_excess   tail_share minus gaussian_tail_share: the tail beyond a Gaussian truncated at
                zero (about 3.0% beyond mean + 2 sd, not the untruncated 2.3%) of the same
                mean and sd; exponential_tail_excess the same of the exponential sample
  stiff_doublings  log2 of the living stiff cells at the end over the stiff cells of the
                first frame: how far the stiff cells proliferated
  stiff_load_excess  the mean contact pressure (ftotal / perimeter, nN/um) of the living stiff
                cells with contacts over that of the soft ones, minus 1 (fmean, a force per
                neighbour, grows with a cell's size; this does not); shuffled_load_excess with
                the types shuffled once

  relaxation_ratio  in a run with -var relax C (divisions off after the growth): the median
                contact force at the end over that at the stop (the paper's S4: below 0.1)

  interpenetration_stiff_stiff, _stiff_soft, _soft_soft  the share of the contact pairs of
                that kind (living and dead cells) in which a bead of one cell lies inside the
                other's ring; inside_beads_... the beads inside, in all

A measure a run cannot give (no such cells) is empty (nan): the report then says the claim
was not measured. The shuffles are seeded by the run's seed (the chance share averages 200 of them), so each
run's values are reproducible.
"""
import argparse
import csv
import json
import multiprocessing
import re
import sys
from pathlib import Path

import numpy as np

from scipy.spatial import ConvexHull, cKDTree

from epicell2d import columns, dumps, orientation, tissue
from epicell2d.relaxation import series
from epicell2d.report import write_rows
from epicell2d.stats import tail_share
from epicell2d.celltypes import SOFT, STIFF
from epicell2d.contacts import components

MEASURES = ("living", "soft_living", "stiff_living", "porosity", "soft_matrix", "stiff_matrix",
            "stiff_clustering", "shuffled_stiff_clustering", "stiff_force_excess",
            "shuffled_force_excess",
            "growth_rate", "soft_growth_rate", "area_peak", "area_peak_offset", "collapsed_stiff_share",
            "tail_share", "gaussian_tail_share", "exponential_tail_share",
            "orientation_row1", "orientation_row2", "rotated_orientation_row1",
            "rotated_orientation_row2", "death_type_excess", "shuffled_death_type_excess",
            "stiff_boundary_death_excess", "shuffled_stiff_boundary_death_excess",
            "fmean_p95", "ftotal_p95", "stiff_boundary_force_excess",
            "shuffled_stiff_boundary_force_excess", "soft_boundary_force_excess",
            "shuffled_soft_boundary_force_excess", "inside_over_far", "far_over_inside",
            "soft_at_stiff_force_excess", "shuffled_soft_at_stiff_force_excess",
            "stiff_nn_ratio", "shuffled_stiff_nn_ratio",
            "tail_excess", "exponential_tail_excess", "stiff_doublings", "stiff_load_excess",
            "shuffled_load_excess", "relaxation_ratio",
            "interpenetration_stiff_stiff", "interpenetration_stiff_soft", "interpenetration_soft_soft",
            "inside_beads_stiff_stiff", "inside_beads_stiff_soft", "inside_beads_soft_soft",
            "shuffled_inside_over_far")
SHUFFLES = 200
LAST_FRAMES = 5         # the last frames pooled for distributions (rules.json: last frames)
A_DIV = 100.0           # um^2, the division area the area claims name
NAN = float("nan")


def largest_share(ids, a, b):
    """Share of `ids` in their largest group connected by the contact pairs (a, b) between
    two of them; nan without ids."""
    if len(ids) == 0:
        return float("nan")
    return float(components(ids, np.asarray(a), np.asarray(b))[0] / len(set(int(i) for i in ids)))


def stiff_contact_share(stiff, a, b):
    """Share of the contacts with a stiff cell at one end that have stiff cells at both
    (`stiff`: a set of cell IDs); nan without such contacts."""
    sa = np.array([int(x) in stiff for x in a], bool)
    sb = np.array([int(x) in stiff for x in b], bool)
    touching = sa | sb
    return float((sa & sb).sum() / touching.sum()) if touching.any() else float("nan")


def clustering(ids, is_stiff, a, b, rng):
    """stiff_contact_share over its mean with the types shuffled among `ids`, minus 1."""
    share = stiff_contact_share(set(ids[is_stiff].tolist()), a, b)
    chance = np.mean([stiff_contact_share(set(ids[rng.permutation(is_stiff)].tolist()), a, b)
                      for _ in range(SHUFFLES)])
    return share / chance - 1.0 if chance > 0 else float("nan")


def force_excess(force, is_stiff):
    soft = force[~is_stiff]
    return float(force[is_stiff].mean() / soft.mean() - 1.0) if is_stiff.any() and soft.size and \
        soft.mean() > 0 else float("nan")


def gaussian_sample(n, mean, sd, rng):
    """n draws of a Gaussian of `mean` and `sd`, negatives redrawn (forces are >= 0)."""
    out = rng.normal(mean, sd, n)
    for _ in range(100):
        bad = out < 0
        if not bad.any():
            break
        out[bad] = rng.normal(mean, sd, int(bad.sum()))
    return np.abs(out)


def area_peak(areas, bandwidth=5.0, floor=35.0):
    """The mode (um^2) of a Gaussian kernel density of the areas above `floor`; nan without
    any."""
    a = np.asarray(areas, float)
    a = a[a > floor]
    if a.size == 0:
        return NAN
    grid = np.arange(floor, max(a.max(), floor) + 3 * bandwidth, 0.25)
    density = np.exp(-0.5 * ((grid[:, None] - a[None, :]) / bandwidth) ** 2).sum(axis=1)
    return float(grid[np.argmax(density)])


def growth_rate(times, counts, t_half):
    """ln(N(t_half) / N(0)) / t_half from a count series; needs a row at t_half exactly."""
    times, counts = np.asarray(times, float), np.asarray(counts, float)
    at = np.flatnonzero(np.isclose(times, t_half, rtol=0, atol=1e-6 * max(t_half, 1.0)))
    if not at.size or counts[0] <= 0 or counts[at[0]] <= 0:
        return NAN
    return float(np.log(counts[at[0]] / counts[0]) / (t_half - times[0]))


def ratio_excess(values, group, other):
    """mean(values[group]) / mean(values[other]) - 1; nan when either is empty."""
    if not group.any() or not other.any() or values[other].mean() <= 0:
        return NAN
    return float(values[group].mean() / values[other].mean() - 1.0)


def shuffled_within(labels, pool, rng):
    """`labels` (bool per cell) with the labels of the cells in `pool` (bool) shuffled among
    them; False outside the pool."""
    out = np.zeros_like(labels)
    out[pool] = labels[pool][rng.permutation(int(pool.sum()))]
    return out


def shuffled_excess(values, group, other, rng):
    """ratio_excess with the labels of the cells in group | other shuffled among them."""
    pool = group | other
    g = shuffled_within(group, pool, rng)
    return ratio_excess(values, g, pool & ~g)


def dead_share_gap(alive, first, second):
    """Dead share of the cells `first` minus that of `second` (bool masks); nan if empty."""
    if not first.any() or not second.any():
        return NAN
    return float(np.mean(~alive[first]) - np.mean(~alive[second]))


def neighbours_of(ids, a, b):
    """{cell ID: set of the cell IDs it has a contact with}."""
    out = {int(i): set() for i in ids}
    for p, q in zip(a.tolist(), b.tolist()):
        if p in out and q in out:
            out[p].add(q)
            out[q].add(p)
    return out


def nn_distance(xy):
    """Mean distance from each point to its nearest other point; nan with fewer than 2."""
    if len(xy) < 2:
        return NAN
    return float(cKDTree(xy).query(xy, k=2)[0][:, 1].mean())


def nn_ratio(xy, is_stiff, rng, labels=None):
    """nn_distance of the stiff cells' centroids over its mean with the types shuffled among
    the cells (SHUFFLES draws); `labels` replaces the observed labelling."""
    labels = is_stiff if labels is None else labels
    observed = nn_distance(xy[labels])
    chance = np.mean([nn_distance(xy[rng.permutation(is_stiff)]) for _ in range(SHUFFLES)])
    return float(observed / chance) if chance > 0 else NAN


def hull_area(xy):
    return float(ConvexHull(xy).volume)


def run_log(folder):
    folder = Path(folder)
    return folder / "log.log" if (folder / "log.log").exists() else folder / "log.lammps"


def growth_measures(folder, thermo):
    """growth_rate (the log's living cells) and soft_growth_rate (the cells dump's living soft
    cells) over the run's first half."""
    time, step = np.asarray(thermo["v_time"], float), np.asarray(thermo["Step"], int)
    t_half = 0.5 * (time[-1] - time[0]) + time[0]
    out = {"growth_rate": growth_rate(time, thermo[columns.divide("living")], t_half)}
    clock = dict(zip(step.tolist(), time.tolist()))
    times, soft = [], []
    for frame in dumps.read_local(Path(folder) / "cells.dump.gz"):
        if frame.timestep in clock:
            c = columns.named(frame.columns, "cell", columns.CELL)
            times.append(clock[frame.timestep])
            soft.append(int(((np.asarray(c["alive"]) > 0) & (np.asarray(c["type"]) == SOFT)).sum()))
    out["soft_growth_rate"] = growth_rate(times, soft, t_half) if times else NAN
    return out


def orientation_rows(beads_frame, cells_cols, contact_cols, rng):
    """cos 2 theta of the soft cells of rows 1 and 2 of one frame, and the same with each
    cell's axis turned by a random angle: four arrays."""
    empty = [np.empty(0)] * 4
    c = columns.named(cells_cols, "cell", columns.CELL)
    ids, types = np.asarray(c["id"], int), np.asarray(c["type"], int)
    alive = np.asarray(c["alive"]) > 0
    stiff_ids = set(ids[alive & (types == STIFF)].tolist())
    soft_ids = set(ids[alive & (types == SOFT)].tolist())
    if not stiff_ids or not soft_ids:
        return empty
    nb = neighbours_of(ids[alive], np.asarray(contact_cols[columns.contact("a")], int),
                       np.asarray(contact_cols[columns.contact("b")], int))
    row1 = {i for i in soft_ids if nb[i] & stiff_ids}
    row2 = {i for i in soft_ids - row1 if nb[i] & row1}
    cells = tissue.build_cells(beads_frame)
    angles = orientation.interface_angles(cells, SOFT, [STIFF])
    turned = angles["axis"] + rng.uniform(0.0, np.pi, angles["axis"].size)
    n = angles["normal"]
    cos2 = 2.0 * angles["abs_cos"] ** 2 - 1.0
    cos2_turned = 2.0 * (np.cos(turned) * n[:, 0] + np.sin(turned) * n[:, 1]) ** 2 - 1.0
    mols = angles["mol"].tolist()
    in1 = np.array([m in row1 for m in mols], bool)
    in2 = np.array([m in row2 for m in mols], bool)
    return cos2[in1], cos2[in2], cos2_turned[in1], cos2_turned[in2]


def boundary_stiff_cells(beads, types_of, reach=1.0):
    """Per stiff cell ID (living or dead): whether one of its beads lies within `reach` um of a
    soft cell's bead."""
    mol = np.asarray(beads["mol"], int)
    xy = np.column_stack([beads["xu"], beads["yu"]])
    kind = np.array([types_of.get(m, 0) for m in mol.tolist()])
    soft, stiff = kind == SOFT, kind == STIFF
    if not soft.any() or not stiff.any():
        return {}
    d = cKDTree(xy[soft]).query(xy[stiff], distance_upper_bound=reach)[0]
    near = {}
    for m, close in zip(mol[stiff].tolist(), np.isfinite(d).tolist()):
        near[m] = near.get(m, False) or close
    return near


def later_measures(folder, seed, c, contacts, beads):
    """The measures of the claims added on 2026-12-24 (the module's docstring); `c` the last
    frame's cell columns by name, `contacts` and `beads` its frames' columns."""
    folder = Path(folder)
    rng = np.random.default_rng(1000 + int(seed))
    out = growth_measures(folder, dumps.read_log(run_log(folder))[-1])
    ids, types = np.asarray(c["id"], int), np.asarray(c["type"], int)
    alive, area = np.asarray(c["alive"]) > 0, np.asarray(c["area"], float)
    stiff, soft = types == STIFF, types == SOFT
    peak = area_peak(area[alive])
    out["area_peak"] = peak
    out["area_peak_offset"] = abs(peak / A_DIV - 0.9) if np.isfinite(peak) else NAN
    out["collapsed_stiff_share"] = float(np.sum(stiff & (area >= 10.0) & (area <= 30.0)) / len(ids))
    # contact forces of the last frames, pooled within the run
    force = np.concatenate([np.asarray(f.columns[columns.contact("fmag")], float)
                            for f in dumps.read_local(folder / "contacts.dump.gz", slice(-LAST_FRAMES, None))])
    out["tail_share"] = tail_share(force)
    out["gaussian_tail_share"] = tail_share(gaussian_sample(force.size, force.mean(), force.std(), rng))
    out["exponential_tail_share"] = tail_share(rng.exponential(force.mean(), force.size))
    out["tail_excess"] = out["tail_share"] - out["gaussian_tail_share"]
    out["exponential_tail_excess"] = out["exponential_tail_share"] - out["gaussian_tail_share"]
    # how far the stiff cells proliferated: doublings of the living stiff cells since the start
    first = columns.named(next(dumps.read_local(folder / "cells.dump.gz", 0)).columns, "cell", columns.CELL)
    start = int(((np.asarray(first["alive"]) > 0) & (np.asarray(first["type"]) == STIFF)).sum())
    now = int((alive & stiff).sum())
    out["stiff_doublings"] = float(np.log2(now / start)) if start > 0 and now > 0 else NAN
    # the load per membrane length (contact pressure: the sum of a cell's contact forces over
    # its perimeter, nN/um), stiff over soft minus 1; free of the cells' sizes, which fmean is not
    load = np.asarray(c["ftotal"], float) / np.asarray(c["perimeter"], float)
    touch = alive & (np.asarray(c["contacts"], float) > 0)
    out["stiff_load_excess"] = force_excess(load[touch], stiff[touch])
    # its own generator, so the shuffles of the measures before it stay as they were
    out["shuffled_load_excess"] = force_excess(
        load[touch], np.random.default_rng(2000 + int(seed)).permutation(stiff[touch]))
    # orientation in rows 1 and 2, the last frames pooled
    rows = [[], [], [], []]
    for bf, cf, kf in zip(dumps.read_dump(folder / "beads.dump.gz", slice(-LAST_FRAMES, None)),
                          dumps.read_local(folder / "cells.dump.gz", slice(-LAST_FRAMES, None)),
                          dumps.read_local(folder / "contacts.dump.gz", slice(-LAST_FRAMES, None))):
        if not bf.timestep == cf.timestep == kf.timestep:
            raise SystemExit(f"measures: {folder}: the dumps' last frames are at different steps")
        for k, v in enumerate(orientation_rows(bf, cf.columns, kf.columns, rng)):
            rows[k].append(v)
    names = ("orientation_row1", "orientation_row2", "rotated_orientation_row1", "rotated_orientation_row2")
    for name, parts in zip(names, rows):
        v = np.concatenate(parts) if parts else np.empty(0)
        out[name] = float(v.mean()) if v.size else NAN
    # death by type and by place
    out["death_type_excess"] = dead_share_gap(alive, stiff, soft)
    shuffled = rng.permutation(types)
    out["shuffled_death_type_excess"] = dead_share_gap(alive, shuffled == STIFF, shuffled == SOFT)
    near = boundary_stiff_cells(beads, dict(zip(ids.tolist(), types.tolist())))
    at = np.array([near.get(i, False) for i in ids.tolist()], bool) & stiff
    out["stiff_boundary_death_excess"] = dead_share_gap(alive, at, stiff & ~at)
    at_shuffled = shuffled_within(at, stiff, rng)
    out["shuffled_stiff_boundary_death_excess"] = dead_share_gap(alive, at_shuffled, stiff & ~at_shuffled)
    # force scale and forces by place, living cells with contacts
    fmean, ftotal = np.asarray(c["fmean"], float), np.asarray(c["ftotal"], float)
    touching = alive & (np.asarray(c["contacts"], float) > 0)
    out["fmean_p95"] = float(np.percentile(fmean[touching], 95)) if touching.any() else NAN
    out["ftotal_p95"] = float(np.percentile(ftotal[touching], 95)) if touching.any() else NAN
    nb = neighbours_of(ids[alive], np.asarray(contacts[columns.contact("a")], int),
                       np.asarray(contacts[columns.contact("b")], int))
    soft_ids = set(ids[alive & soft].tolist())
    stiff_ids = set(ids[alive & stiff].tolist())
    boundary_stiff_ids = {i for i in stiff_ids if nb[i] & soft_ids}
    def mask(pick):
        return np.array([i in pick for i in ids.tolist()], bool) & touching
    b_stiff = mask(boundary_stiff_ids)
    far = mask({i for i in stiff_ids - boundary_stiff_ids if not nb[i] & boundary_stiff_ids})
    b_soft = mask({i for i in soft_ids if nb[i] & stiff_ids})
    inside = mask({i for i in soft_ids if not nb[i] & stiff_ids})
    out["stiff_boundary_force_excess"] = ratio_excess(fmean, b_stiff, far)
    out["shuffled_stiff_boundary_force_excess"] = shuffled_excess(fmean, b_stiff, far, rng)
    out["soft_boundary_force_excess"] = ratio_excess(fmean, b_soft, inside)
    out["shuffled_soft_boundary_force_excess"] = shuffled_excess(fmean, b_soft, inside, rng)
    out["inside_over_far"] = ratio_excess(fmean, inside, far)
    out["far_over_inside"] = ratio_excess(fmean, far, inside)
    # far_over_inside mirrors inside_over_far (1 / (1 + x) - 1), so it cannot fail on its own;
    # this control can: the inside and far labels shuffled among the same cells
    # (the mean of 200 shuffles, the null expectation: with the types' forces far apart, one
    # shuffle's spread alone would reach the claim's threshold)
    shuffles = np.random.default_rng(3000 + int(seed))
    out["shuffled_inside_over_far"] = float(np.mean(
        [shuffled_excess(fmean, inside, far, shuffles) for _ in range(SHUFFLES)]))
    # the mixture's soft cells at stiff cells: the same quantity as the tumour's soft boundary
    out["soft_at_stiff_force_excess"] = out["soft_boundary_force_excess"]
    out["shuffled_soft_at_stiff_force_excess"] = out["shuffled_soft_boundary_force_excess"]
    # stiff networks: nearest-neighbour distances of the living cells' centroids
    mol = np.asarray(beads["mol"], int)
    cells_of, inverse = np.unique(mol, return_inverse=True)
    centroid = np.column_stack([np.bincount(inverse, np.asarray(beads[k], float)) / np.bincount(inverse)
                                for k in ("xu", "yu")])
    kind = dict(zip(ids.tolist(), types.tolist()))
    living_ids = set(ids[alive].tolist())
    keep = np.array([m in living_ids for m in cells_of.tolist()], bool)
    is_stiff = np.array([kind.get(m) == STIFF for m in cells_of[keep].tolist()], bool)
    xy = centroid[keep]
    out["stiff_nn_ratio"] = nn_ratio(xy, is_stiff, rng)
    out["shuffled_stiff_nn_ratio"] = nn_ratio(xy, is_stiff, rng, labels=rng.permutation(is_stiff))
    return out


def interpenetration(beads, cell_type, a, b):
    """Per kind of contact pair ("stiff_stiff", "stiff_soft", "soft_soft"): the share of the
    contact pairs (a, b) in which a bead of one cell lies inside the other's ring (the paper's
    "cells interpenetrate"; dead cells included, as the paper's happen where cells die), and
    the beads inside in all. `beads` the frame's columns (id, mol, xu, yu), `cell_type`
    {cell ID: type}; each ring in the order of its bead IDs (the cell convention)."""
    from matplotlib.path import Path as Polygon
    ids, mol = np.asarray(beads["id"], int), np.asarray(beads["mol"], int)
    xy = np.column_stack([beads["xu"], beads["yu"]])
    order = np.lexsort((ids, mol))
    mol_sorted, xy_sorted = mol[order], xy[order]     # sorted once, not once a cell
    cuts = np.flatnonzero(np.diff(mol_sorted)) + 1
    rings = {int(mol_sorted[lo]): xy_sorted[lo:hi] for lo, hi in zip(np.r_[0, cuts], np.r_[cuts, len(order)])}
    polygons = {}
    kinds = {(STIFF, STIFF): "stiff_stiff", (STIFF, SOFT): "stiff_soft", (SOFT, STIFF): "stiff_soft",
             (SOFT, SOFT): "soft_soft"}
    pairs = {k: 0 for k in set(kinds.values())}
    hit = dict(pairs)
    inside = dict(pairs)
    for p, q in zip(a, b):
        p, q = int(p), int(q)
        kind = kinds.get((cell_type.get(p), cell_type.get(q)))
        if kind is None or p not in rings or q not in rings:
            continue
        for c in (p, q):
            if c not in polygons:
                polygons[c] = Polygon(rings[c])
        n = int(polygons[q].contains_points(rings[p]).sum() + polygons[p].contains_points(rings[q]).sum())
        pairs[kind] += 1
        hit[kind] += n > 0
        inside[kind] += n
    return {f"interpenetration_{k}": (hit[k] / pairs[k] if pairs[k] else NAN) for k in pairs} | \
        {f"inside_beads_{k}": inside[k] for k in pairs}


def relaxation_ratio(folder):
    """The median contact force at the run's end over its median at the stop of
    proliferation (a scene run with -var relax C; tools/report/relaxation.py), else nan."""
    folder = Path(folder)
    if len(dumps.read_log(run_log(folder))) < 2:
        return NAN
    rows = series(folder)
    return float(rows[-1][4]) if rows else NAN


def measure(folder, seed=0):
    """The measures of one run folder (cells.dump.gz, contacts.dump.gz, beads.dump.gz and
    its log); `seed` seeds the shuffles."""
    folder = Path(folder)
    # the last frame of each (select -1, as the dump readers take it)
    cells = next(dumps.read_local(folder / "cells.dump.gz", -1)).columns
    contacts = next(dumps.read_local(folder / "contacts.dump.gz", -1)).columns
    beads = next(dumps.read_dump(folder / "beads.dump.gz", -1)).columns
    c = columns.named(cells, "cell", columns.CELL)
    ids, types = np.asarray(c["id"], int), np.asarray(c["type"], int)
    alive, area = np.asarray(c["alive"]) > 0, np.asarray(c["area"], float)
    a = np.asarray(contacts[columns.contact("a")], int)
    b = np.asarray(contacts[columns.contact("b")], int)
    xy = np.column_stack([beads["xu"], beads["yu"]])
    out = {
        "living": int(alive.sum()),
        "soft_living": int((alive & (types == SOFT)).sum()),
        "stiff_living": int((alive & (types == STIFF)).sum()),
        "porosity": 1.0 - float(area.sum()) / hull_area(xy),
        "soft_matrix": largest_share(ids[alive & (types == SOFT)], a, b),
        "stiff_matrix": largest_share(ids[alive & (types == STIFF)], a, b),
    }
    # contacts between living cells only, and the living cells' types
    living_ids = set(ids[alive].tolist())
    keep = np.array([int(p) in living_ids and int(q) in living_ids for p, q in zip(a, b)], bool)
    la, lb = a[keep], b[keep]
    lid, lstiff = ids[alive], types[alive] == STIFF
    rng = np.random.default_rng(seed)
    out["stiff_clustering"] = clustering(lid, lstiff, la, lb, rng)
    shuffled = rng.permutation(lstiff)
    out["shuffled_stiff_clustering"] = clustering(lid, shuffled, la, lb, rng)
    fmean = np.asarray(c["fmean"], float)[alive]
    touching = np.asarray(c["contacts"], float)[alive] > 0
    out["stiff_force_excess"] = force_excess(fmean[touching], lstiff[touching])
    # one random labelling, as the observed one is: a draw of the null, with its spread
    out["shuffled_force_excess"] = force_excess(fmean[touching], rng.permutation(lstiff[touching]))
    out.update(later_measures(folder, seed, c, contacts, beads))
    out["relaxation_ratio"] = relaxation_ratio(folder)
    out.update(interpenetration(beads, dict(zip(ids.tolist(), types.tolist())), a, b))
    # the count the run itself printed, as a check on the frame read
    thermo = dumps.read_log(run_log(folder))[-1]
    printed = int(thermo[columns.divide("living")][-1])
    if printed != out["living"]:
        raise SystemExit(f"measures: {folder}: the last frame has {out['living']} living cells, "
                         f"the log's last thermo line {printed}: the last frame is not the run's end (the dump "
                         f"interval must divide the run's steps: ensemble.py --var every 3500 for "
                         f"the quick and paper scenes)")
    return out


def stopped_runs(ens, index):
    """The ensemble's seeds that ran and stopped before their end: (ensemble, seed, the step
    LAMMPS's error names, or -1, and the error's text), from each one's run.json."""
    out = []
    for seed in index["seeds"]:
        if seed in index["complete"]:
            continue
        record = json.loads((ens / f"seed-{seed}" / "run.json").read_text())
        error = record.get("error")
        if not error:
            continue    # not run yet, or stopped from outside: no error to report
        text = error.split("ERROR", 1)[-1].split(":", 1)[-1].strip() if "ERROR" in error else error.strip()
        step = re.search(r"at step (\d+)", text)
        out.append({"ensemble": ens.name, "seed": seed, "step": int(step.group(1)) if step else -1,
                    "error": " ".join(text.split())})
    return out


def measured_row(run):
    """One CSV row: the run's measures and its CPU time (from its run.json)."""
    ens, seed = run
    record = json.loads((ens / f"seed-{seed}" / "run.json").read_text())
    return {"ensemble": ens.name, "seed": seed, **measure(ens / f"seed-{seed}", seed),
            "cpu_s": record["cpu_s"]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ensembles", nargs="+", help="ensemble folders of tools/report/ensemble.py")
    ap.add_argument("-o", "--output", required=True, help="the CSV to write")
    ap.add_argument("--stopped", help="also write the runs that stopped (ensemble, seed, step, "
                    "error: from their run.json) to this CSV")
    ap.add_argument("--jobs", type=int, default=1, help="measure this many runs at once "
                    "(processes; the rows and their order do not depend on it)")
    ap.add_argument("--update", action="store_true", help="merge into -o (and --stopped) as they "
                    "are: the runs measured now replace their rows (complete or stopped), the other "
                    "rows are kept as written, and every row is sorted by ensemble and seed")
    ap.add_argument("--seed", type=int, action="append", help="measure only this seed of the folders "
                    "(repeatable; with --update the other rows are kept): a run just ended, without "
                    "measuring its folder's other runs again")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error(f"--jobs {args.jobs}: give at least 1 (the number of runs measured at once)")
    fields = ["ensemble", "seed", *MEASURES, "cpu_s"]
    stop_fields = ["ensemble", "seed", "step", "error"]
    kept, kept_stopped = ([], []) if not args.update else (
        kept_rows(args.output, fields, "-o"), kept_rows(args.stopped, stop_fields, "--stopped"))
    runs, stopped, planned = [], [], set()
    for ens in map(Path, args.ensembles):
        index = json.loads((ens / "ensemble.json").read_text())
        planned.update(index["seeds"])
        stopped += stopped_runs(ens, index)
        runs += [(ens, seed) for seed in index["complete"]]
    if args.seed:
        unknown = sorted(set(args.seed) - planned)
        if unknown:
            ap.error(f"--seed {' '.join(map(str, unknown))}: no folder given runs it (their ensemble.json "
                     "lists the seeds they run): name a seed of those folders, or leave --seed out")
        runs = [r for r in runs if r[1] in args.seed]
        stopped = [r for r in stopped if r["seed"] in args.seed]
    if args.jobs == 1:
        rows = [measured_row(run) for run in runs]
    else:
        with multiprocessing.Pool(args.jobs) as pool:
            rows = pool.map(measured_row, runs, chunksize=1)
    if args.update:
        # a run measured now replaces its earlier row in either file (a stopped run run again)
        now = {(r["ensemble"], str(r["seed"])) for r in rows + stopped}
        order = lambda r: (r["ensemble"], int(r["seed"]))
        rows = sorted([r for r in kept if (r["ensemble"], r["seed"]) not in now] + rows, key=order)
        stopped = sorted([r for r in kept_stopped if (r["ensemble"], r["seed"]) not in now] + stopped, key=order)
    write_rows(args.output, rows, fields)
    print(f"measures: {len(rows)} runs of {len({r['ensemble'] for r in rows})} ensembles -> {args.output}"
          + (f" ({len(rows) - len(kept)} new)" if args.update else ""))
    if args.stopped:
        write_rows(args.stopped, stopped, stop_fields)
        print(f"measures: {len(stopped)} stopped runs -> {args.stopped}")
    return 0


def kept_rows(path, fields, option):
    """The rows of a measures CSV that --update merges into (none if it does not exist yet),
    as written; refused unless its columns are `fields`, so no measure is lost or shifted."""
    if path is None or not Path(path).exists():
        return []
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != fields:
            missing = [c for c in fields if c not in (reader.fieldnames or [])]
            raise SystemExit(f"measures: {option} {path}: its columns are not this version's "
                             f"({'missing ' + ', '.join(missing) if missing else 'other order or more columns'}); "
                             "--update keeps a file's rows only under the same columns: measure "
                             "its folders again without --update, or write to another file")
        return list(reader)


if __name__ == "__main__":
    sys.exit(main())

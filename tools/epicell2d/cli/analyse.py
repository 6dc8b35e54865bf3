# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Analyse EpiCell2D LAMMPS output (units micro: µm, µs, pg, nN).

  epicell-analyse snapshot DUMP     picture (or movie) of the cells of a frame
  epicell-analyse areas DUMP        cell-area histogram per type
  epicell-analyse forces LOCAL      contact-force distribution P(F), Gaussian core + exponential tail fits
  epicell-analyse growth DUMP|--log number of cells per type against time
  epicell-analyse neighbours LOCAL  number of contacting neighbour cells per cell (polygon classes;
                                    --interior: only the cells their neighbours surround)
  epicell-analyse orientation DUMP  long-axis angle of cells to the interface with another type

DUMP is a `dump custom` per-bead file (plain or gzip) with at least id, mol,
type and positions (xu yu, or x y with or without ix iy); LOCAL is a `dump
local` file of cell-cell contacts. Each analysis writes its picture (PNG, PDF,
... by the extension of -o) and its numbers beside it: STEM.csv and STEM.json.
"""

import argparse
import sys

import numpy as np

from .. import columns, contacts, dumps, report, tissue

# matplotlib and scipy take a second to load: main() imports these after the
# arguments are parsed, so that --help and option errors answer at once
draw = orientation = stats = None

UNITS = {"area": "µm²", "force": "nN", "length": "µm", "time": "µs"}


# ---------------------------------------------------------------- options

def frame_option(parser, default):
    parser.add_argument("--frame", default=default, metavar="SEL",
                        help=f"frames to use: last, all, an index N (0 = first, -1 = last) or a slice A:B[:S] "
                             f"of frame indices (default: {default})")


def common_options(parser, output):
    parser.add_argument("-o", "--output", default=output,
                        help=f"picture to write, PNG/PDF/SVG by extension; the numbers go to the same stem "
                             f".csv and .json (default: {output})")
    parser.add_argument("--progress", action="store_true", help="show a progress bar on stderr while reading")


def role_options(parser):
    group = parser.add_argument_group("per-bead dump columns",
                                      "which column plays each role (defaults: the first present of the list)")
    for role, candidates in tissue.ROLES.items():
        group.add_argument(f"--col-{role}", metavar="COL", dest=f"col_{role}",
                           help=f"{role} column (default: {'|'.join(candidates)})")


def contact_options(parser):
    group = parser.add_argument_group("contact dump columns")
    group.add_argument("--cells", nargs=2, metavar="COL", help="columns of the two cell (molecule) IDs "
                       "(default: the first two columns)")
    group.add_argument("--force", metavar="COL", help="column of the contact force magnitude in nN (default: "
                       "the column named *fmag*, else the fifth column)")
    group.add_argument("--dump", metavar="DUMP", help="per-bead dump giving each cell's type, matched by "
                       "timestep (the latest earlier frame when there is no exact match)")


def time_option(parser):
    parser.add_argument("--dt", type=float, help="timestep in µs, to show time instead of timestep")


def roles_from(args):
    return {role: getattr(args, f"col_{role}") for role in tissue.ROLES}


def build_parser():
    parser = argparse.ArgumentParser(prog="epicell-analyse", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True,
                                     metavar="{snapshot,areas,forces,growth,neighbours,orientation}")

    snap = commands.add_parser(
        "snapshot", help="picture or movie of the cells",
        description="Draw the cells of one frame as filled polygons: by type (1 stiff red, 2 soft blue, dead "
                    "grey), by a per-cell value (--color-by), or with membranes coloured by a per-bead value "
                    "(--membrane). Writes the picture, and STEM.csv (one row per cell) and STEM.json.")
    snap.add_argument("dump", help="per-bead dump (dump custom), plain or .gz")
    common_options(snap, "snapshot.png")
    snap.add_argument("--frame", metavar="SEL",
                      help="frame to draw: last, an index N (0 = first, -1 = last); for --movie also all or a "
                           "slice A:B[:S] (default: last; all for --movie)")
    colour = snap.add_mutually_exclusive_group()
    colour.add_argument("--color-by", metavar="COL",
                        help="colour cells by the per-cell mean of this per-bead column, or by 'area', the "
                             "ring's own area in µm²")
    colour.add_argument("--membrane", metavar="COL",
                        help="colour membranes by this per-bead column (e.g. strain) on a diverging scale "
                             "centred at 0")
    snap.add_argument("--label", help="colour-bar label, with the unit, e.g. 'mean contact force (nN)'")
    snap.add_argument("--vmin", type=float, help="lower end of the colour scale")
    snap.add_argument("--vmax", type=float, help="upper end of the colour scale")
    snap.add_argument("--cmap", help="matplotlib colour map (default: viridis; RdBu_r for --membrane)")
    snap.add_argument("--alive", metavar="COL", help="per-bead column that is 0 for dead cells (drawn grey)")
    snap.add_argument("--mark-type", type=int, metavar="T", help="white dots on the centroids of type-T cells")
    snap.add_argument("--unit10", action="store_true",
                      help="axes in units of 10 µm (as the paper) instead of µm")
    snap.add_argument("--limits", type=float, nargs=4, metavar=("XLO", "XHI", "YLO", "YHI"),
                      help="axis limits in µm (default: the box and all cells)")
    snap.add_argument("--movie", metavar="OUT.mp4",
                      help="write the selected frames as a movie through ffmpeg instead of one picture")
    snap.add_argument("--fps", type=float, default=10.0, help="movie frames per second (default: 10)")
    time_option(snap)
    role_options(snap)
    snap.set_defaults(run=run_snapshot)

    areas = commands.add_parser(
        "areas", help="cell-area histogram per type",
        description="Histogram of cell areas (shoelace area of each ring, µm²) per cell type, pooled over "
                    "the selected frames; dead cells (--alive) are a class of their own. The JSON gives per "
                    "class the count, mean, quartiles, the main peak and the collapsed-cell peak and fraction.")
    areas.add_argument("dump", help="per-bead dump (dump custom), plain or .gz")
    common_options(areas, "areas.png")
    frame_option(areas, "last")
    areas.add_argument("--bin-width", type=float, default=2.0, help="bin width in µm² (default: 2)")
    areas.add_argument("--max-area", type=float,
                       help="upper end of the histogram in µm² (default: largest cell)")
    areas.add_argument("--collapsed", type=float, default=50.0,
                       help="cells below this area in µm² count as collapsed (default: 50)")
    areas.add_argument("--density", action="store_true", help="plot probability density instead of counts")
    areas.add_argument("--alive", metavar="COL", help="per-bead column that is 0 for dead cells")
    role_options(areas)
    areas.set_defaults(run=run_areas)

    forces = commands.add_parser(
        "forces", help="contact-force distribution with core and tail fits",
        description="Normalised histogram P(F) of the contact forces of a dump local of cell-cell contacts, "
                    "with a fit of a Gaussian core a*exp(-(F-F0)^2/(2 s^2)) below a crossover Fc and an "
                    "exponential tail b*exp(-F/F1) above it: Poisson maximum likelihood on the binned counts, "
                    "Fc found by profiling the deviance over bin edges and then refined with the other "
                    "parameters (or fixed with --crossover / --tail-quantile). With --dump the contacts are "
                    "also split by class (stiff-stiff, stiff-soft, soft-soft).")
    forces.add_argument("local", help="dump local of contacts, plain or .gz")
    common_options(forces, "forces.png")
    frame_option(forces, "last")
    contact_options(forces)
    forces.add_argument("--bin-width", type=float, help="bin width in nN (default: Freedman-Diaconis, "
                        "20 to 200 bins)")
    fixed = forces.add_mutually_exclusive_group()
    fixed.add_argument("--crossover", type=float, metavar="F", help="fix the crossover Fc at F nN")
    fixed.add_argument("--tail-quantile", type=float, metavar="Q",
                       help="fix the crossover at the Q-quantile of the forces, e.g. 0.8")
    cut = forces.add_mutually_exclusive_group()
    cut.add_argument("--max-force", type=float, default=None,
                     help="leave out contacts above this force in nN (e.g. with collapsed, "
                          "interpenetrating dead cells); how many is printed and recorded")
    cut.add_argument("--max-force-median", type=float, default=None, metavar="K",
                     help="leave out contacts above K times the median force of the selected frames: "
                          "a cut that follows the tissue's force scale (which grows with the pressure)")
    forces.add_argument("--living", metavar="COL",
                        help="(needs --dump) per-bead column that is 0 for dead cells: leave out the contacts "
                             "of dead cells (collapsed rings pressed into their neighbours); how many is "
                             "printed and recorded")
    forces.add_argument("--min-count", type=int, default=200,
                        help="fit only classes with at least this many contacts (default: 200)")
    role_options(forces)
    forces.set_defaults(run=run_forces)

    growth = commands.add_parser(
        "growth", help="number of cells per type against time",
        description="N(t) per cell type from the frames of a per-bead dump (dead cells, with --alive, "
                    "counted apart), or from thermo columns of a LAMMPS log (--log with --columns). The JSON "
                    "gives per class the first, last and largest count and the exponential growth rate "
                    "(least squares of ln N against time).")
    growth.add_argument("dump", nargs="?", help="per-bead dump (dump custom), plain or .gz")
    common_options(growth, "growth.png")
    frame_option(growth, "all")
    growth.add_argument("--log", help="LAMMPS log file to read the counts from instead of a dump")
    growth.add_argument("--columns", nargs="+", metavar="COL", help="--log: thermo columns holding the counts")
    growth.add_argument("--labels", nargs="+", metavar="NAME", help="--log: a legend name per column")
    growth.add_argument("--time-column", default="Step",
                        help="--log: thermo column of the time axis (default: Step; with --dt it is scaled)")
    growth.add_argument("--time-label", help="--log: label of the time axis (default: from the column)")
    growth.add_argument("--alive", metavar="COL", help="per-bead column that is 0 for dead cells")
    growth.add_argument("--log-y", action="store_true", help="logarithmic number axis")
    time_option(growth)
    role_options(growth)
    growth.set_defaults(run=run_growth)

    neighbours = commands.add_parser(
        "neighbours", help="distribution of the number of neighbours per cell",
        description="Polygon class distribution: for each cell the number of distinct cells it touches "
                    "(from the contact rows of a dump local), pooled over the selected frames, per type when "
                    "--dump is given; with --dump, cells without contacts count as 0.")
    neighbours.add_argument("local", help="dump local of contacts, plain or .gz")
    common_options(neighbours, "neighbours.png")
    frame_option(neighbours, "last")
    contact_options(neighbours)
    neighbours.add_argument("--min-force", type=float, metavar="F",
                            help="count a contact only when its force exceeds F nN")
    neighbours.add_argument("--interior", nargs="?", type=float, const=115.0, metavar="DEG",
                            help="(needs --dump) count only interior cells, those whose neighbours surround "
                                 "them: the largest angle between the directions to their neighbours' "
                                 "centroids below DEG (default 115: a hexagon missing one neighbour has "
                                 "120) - the polygon classes of a confluent tissue without its edge")
    role_options(neighbours)
    neighbours.set_defaults(run=run_neighbours)

    orient = commands.add_parser(
        "orientation", help="long-axis orientation of cells near an interface",
        description="For each cell of --type: the angle between its long axis (principal axis of the second "
                    "moment of area of its polygon) and the interface normal, the direction from the nearest "
                    "bead of the other type's cells to the cell's centroid, folded into [0, 90]°: 0° = long "
                    "axis perpendicular to the interface, 90° = parallel. Binned by distance from the "
                    "interface (default 10 µm ≈ one cell row).")
    orient.add_argument("dump", help="per-bead dump (dump custom), plain or .gz")
    common_options(orient, "orientation.png")
    frame_option(orient, "last")
    orient.add_argument("--type", type=int, default=2, help="type of the cells to analyse (default: 2)")
    orient.add_argument("--other", type=int, nargs="+", metavar="T",
                        help="types whose beads form the interface (default: every other type)")
    orient.add_argument("--bin-width", type=float, default=10.0,
                        help="distance bin in µm, about one cell row (default: 10)")
    orient.add_argument("--max-distance", type=float, help="leave out cells farther than this from the interface")
    orient.add_argument("--min-anisotropy", type=float, default=0.0,
                        help="leave out cells rounder than this (l1-l2)/(l1+l2) of their second moments, "
                             "whose long axis is ill defined (default: 0, keep all)")
    orient.add_argument("--unit10", action="store_true", help="distance axis in units of 10 µm")
    role_options(orient)
    orient.set_defaults(run=run_orientation)
    return parser


# ---------------------------------------------------------------- reading

def cells_of(args, path, average=(), frames=None):
    """Cells of each frame of a per-bead dump selected by ``frames`` (default
    --frame), a generator."""
    roles = None
    for frame in dumps.read_dump(path, dumps.parse_selection(frames or args.frame), args.progress):
        roles = roles or tissue.resolve_roles(list(frame.columns), roles_from(args))
        yield tissue.build_cells(frame, roles, average)


def time_axis(timesteps, times, dt):
    """Time values and axis label: the dump's own time, else timestep*dt, else timesteps."""
    if times and all(t is not None for t in times):
        return np.array(times, float), f"time ({UNITS['time']})"
    if dt is not None:
        return np.asarray(timesteps, float) * dt, f"time ({UNITS['time']})"
    return np.asarray(timesteps, float), "timestep"


def type_maps(args):
    """timestep -> {mol: type} from --dump, or None without it."""
    if not args.dump:
        return None
    return {cells.timestep: tissue.type_map(cells) for cells in cells_of(args, args.dump, frames="all")}


def types_at(maps, timestep, warned):
    """The type map of a timestep: exact, else the latest earlier one (warned once)."""
    if timestep in maps:
        return maps[timestep]
    earlier = [t for t in maps if t <= timestep]
    if not earlier:
        warned.add(f"no per-bead frame at or before timestep {timestep}: its contacts are 'unknown'")
        return {}
    warned.add("per-bead and contact dumps are not at the same timesteps: types from the latest earlier "
               "per-bead frame")
    return maps[max(earlier)]


def contact_frames(args):
    """(timestep, contact rows, type map or None) of each selected dump local frame."""
    maps = type_maps(args)
    warned = set()
    found = []
    for frame in dumps.read_local(args.local, dumps.parse_selection(args.frame), args.progress):
        rows = contacts.contact_rows(frame, args.cells, args.force)
        found.append((frame.timestep, rows, None if maps is None else types_at(maps, frame.timestep, warned)))
    for message in sorted(warned):
        print(f"warning: {message}", file=sys.stderr)
    if not found:
        raise ValueError(f"{args.local}: no frame matches --frame {args.frame}")
    return found


def finish(args, fig, table, summary):
    draw.write_figure(fig, args.output)
    csv_path, json_path = report.write_results(args.output, table, summary)
    print(f"epicell-analyse {args.command}: wrote {args.output}, {csv_path}, {json_path}", file=sys.stderr)


# ---------------------------------------------------------------- snapshot

def snapshot_values(args, cells):
    """Per-cell colour values (--color-by) and per-bead membrane values (--membrane), or None."""
    values = membrane = None
    if args.color_by:
        values = cells.area if args.color_by == "area" else cells.values[args.color_by]
    if args.membrane:
        if args.membrane not in cells.beads:
            raise ValueError(f"no column {args.membrane} in the dump; columns: {' '.join(cells.beads)}")
        membrane = np.asarray(cells.beads[args.membrane], float)
    return values, membrane


def snapshot_figure(args, cells, limits, vmin, vmax):
    alive = tissue.alive_mask(cells, args.alive) if args.alive else None
    values, membrane = snapshot_values(args, cells)
    label = args.label or (f"cell area ({UNITS['area']})" if args.color_by == "area" else args.color_by or
                           args.membrane)
    when = cells.time if cells.time is not None else cells.timestep * args.dt if args.dt else None
    title = f"timestep {cells.timestep}" + (f", t = {when:g} µs" if when is not None else "")
    fig, _ = draw.snapshot(cells, color_by=values, label=label, vmin=vmin, vmax=vmax, cmap=args.cmap,
                           membrane=membrane, alive=alive, mark_type=args.mark_type,
                           scale=0.1 if args.unit10 else 1.0, limits=limits, title=title)
    return fig, values, alive


def movie_scale(args, cells):
    """Colour limits for a whole movie: the options, else the first frame's range
    (symmetric about 0 for membranes), so that colours mean the same in every frame."""
    values, membrane = snapshot_values(args, cells)
    if membrane is not None:
        top = np.nanmax(np.abs(membrane))
        return (-top if args.vmin is None else args.vmin), (top if args.vmax is None else args.vmax)
    if values is not None:
        return (np.nanmin(values) if args.vmin is None else args.vmin), \
               (np.nanmax(values) if args.vmax is None else args.vmax)
    return args.vmin, args.vmax


def run_snapshot(args):
    average = [c for c in (args.color_by, args.alive) if c and c != "area"]
    if args.movie:
        def figures():
            limits = scale = None
            for cells in cells_of(args, args.dump, average, args.frame or "all"):
                # the first frame fixes the framing and the colour scale for the whole movie
                limits = limits or args.limits or draw.tissue_limits(cells)
                scale = scale or movie_scale(args, cells)
                yield snapshot_figure(args, cells, limits, *scale)[0]

        count = draw.write_movie(args.movie, figures(), args.fps)
        print(f"epicell-analyse snapshot: wrote {args.movie} ({count} frames)", file=sys.stderr)
        return
    args.frame = args.frame or "last"
    if not isinstance(dumps.parse_selection(args.frame), int):
        raise ValueError("a picture shows one frame: --frame last or N (slices and all are for --movie)")
    cells = next(cells_of(args, args.dump, average), None)
    if cells is None:
        raise ValueError(f"{args.dump}: no frame matches --frame {args.frame}")
    fig, values, alive = snapshot_figure(args, cells, args.limits, args.vmin, args.vmax)
    table = {"mol": cells.mol, "type": cells.type, "nbeads": cells.nbeads, "area": cells.area,
             "cx": cells.centroid[:, 0], "cy": cells.centroid[:, 1]}
    if values is not None:
        table[args.color_by] = values
    if alive is not None:
        table["alive"] = alive.astype(int)
    types, counts = np.unique(cells.type, return_counts=True)
    summary = {"timestep": cells.timestep, "dump": args.dump, "cells": len(cells.mol),
               "cells_per_type": dict(zip(types.tolist(), counts.tolist())),
               "dead": None if alive is None else int(np.count_nonzero(~alive)),
               "mode": "membrane" if args.membrane else "value" if args.color_by else "type",
               "column": args.membrane or args.color_by, "vmin": args.vmin, "vmax": args.vmax,
               "length_unit": "10 µm" if args.unit10 else "µm",
               "box": None if cells.box is None else {"lo": cells.box.lo[:2], "hi": cells.box.hi[:2],
                                                      "periodic": cells.box.periodic[:2]}}
    finish(args, fig, table, summary)


# ---------------------------------------------------------------- areas

def type_label(cell_type):
    return f"type {cell_type} ({contacts.type_name(cell_type)})"


def classes_of(cells, alive_column):
    """Class label per cell, 'type 1 (stiff)', 'type 2 (soft)', ... or 'dead',
    and the colour of each label."""
    alive = tissue.alive_mask(cells, alive_column)
    labels = np.array([type_label(t) for t in cells.type], dtype=object)
    labels[~alive] = "dead"
    colours = {type_label(t): draw.type_colour(t) for t in np.unique(cells.type)}
    return labels, {**colours, "dead": draw.DEAD_COLOUR}


def run_areas(args):
    areas, labels, kinds, steps = [], [], {}, []
    for cells in cells_of(args, args.dump, [args.alive] if args.alive else []):
        cell_labels, _ = classes_of(cells, args.alive)
        areas.append(cells.area)
        labels.append(cell_labels)
        kinds.update({label: (None if label == "dead" else int(t)) for label, t in zip(cell_labels, cells.type)})
        steps.append(cells.timestep)
    if not steps:
        raise ValueError(f"{args.dump}: no frame matches --frame {args.frame}")
    areas, labels = np.concatenate(areas), np.concatenate(labels)
    top = args.max_area if args.max_area else max(areas.max(), args.collapsed) + args.bin_width
    edges = args.bin_width * np.arange(int(np.ceil(top / args.bin_width)) + 1)
    order = sorted(kinds, key=lambda label: (label == "dead", label))
    counts = {label: (kinds[label], np.histogram(areas[labels == label], edges)[0]) for label in order}
    table = {"area_lo": edges[:-1], "area_hi": edges[1:]}
    table.update({f"count {label}": count for label, (_, count) in counts.items()})
    summary = {"dump": args.dump, "timesteps": steps, "unit": UNITS["area"], "bin_width": args.bin_width,
               "collapsed_below": args.collapsed, "classes": {}}
    for label in order:
        sample = areas[labels == label]
        summary["classes"][label] = {
            **stats.describe(sample),
            "peak": stats.histogram_peak(sample, edges, above=args.collapsed),
            "collapsed_peak": stats.histogram_peak(sample, edges, below=args.collapsed),
            "collapsed_fraction": float(np.mean(sample < args.collapsed)) if len(sample) else None}
    summary["all"] = stats.describe(areas)
    finish(args, draw.plot_areas(edges, counts, args.collapsed, args.density), table, summary)


# ---------------------------------------------------------------- forces

def dead_contacts(args, frames):
    """Per contact row of the frames: True when one of its cells is dead (--living)."""
    if args.living is None:
        return np.concatenate([np.zeros(len(rows["i"]), bool) for _, rows, _ in frames])
    if not args.dump:
        raise ValueError("forces --living needs --dump (the per-bead dump with the alive column)")
    dead = {}
    for cells in cells_of(args, args.dump, average=[args.living], frames="all"):
        alive = tissue.alive_mask(cells, args.living)
        dead[cells.timestep] = set(cells.mol[~alive].tolist())
    out = []
    for timestep, rows, _ in frames:
        gone = dead[max((t for t in dead if t <= timestep), default=min(dead))]
        out.append(np.isin(rows["i"], list(gone)) | np.isin(rows["j"], list(gone)))
    return np.concatenate(out)


def run_forces(args):
    frames = contact_frames(args)
    force = np.concatenate([rows["force"] for _, rows, _ in frames])
    if not len(force):
        raise ValueError(f"{args.local}: no contact rows in the selected frames")
    with_dead = dead_contacts(args, frames)
    if with_dead.all():
        raise ValueError(f"{args.local}: every contact of the selected frames has a dead cell (--living)")
    if args.max_force_median is not None:
        args.max_force = args.max_force_median * float(np.median(force[~with_dead]))
    if with_dead.any():
        print(f"{with_dead.sum()} of {len(force)} contacts with a dead cell left out (--living; largest "
              f"{force[with_dead].max():.4g} nN, against {force[~with_dead].max():.4g} nN between living cells)")
    keep = force <= args.max_force if args.max_force is not None else np.ones(len(force), bool)
    if not keep[~with_dead].all():
        print(f"{(~keep & ~with_dead).sum()} of {len(force)} contacts above --max-force {args.max_force:g} nN "
              f"left out (largest {force.max():.4g} nN)")
    keep &= ~with_dead
    force_all, force = force, force[keep]
    samples = {"all": force}
    if frames[0][2] is not None:
        classes = np.concatenate([contacts.contact_classes(rows["i"], rows["j"], types)
                                  for _, rows, types in frames])[keep]
        order = ["stiff-stiff", "stiff-soft", "soft-soft"]
        for label in sorted(set(classes), key=lambda c: (order.index(c) if c in order else len(order), c)):
            samples[label] = force[classes == label]
    edges = stats.bin_edges(force, width=args.bin_width)
    fits, histograms, summary = {}, {}, {
        "local": args.local, "dump": args.dump, "timesteps": [t for t, _, _ in frames],
        "columns": dict(zip(("cell1", "cell2", "force"), frames[0][1]["columns"])), "unit": UNITS["force"],
        "model": "P(F) = a exp(-(F-F0)^2/(2 s^2)) for F < crossover, b exp(-F/F1) above; a, b in 1/nN",
        "method": "Poisson maximum likelihood on binned counts; crossover profiled over bin edges, then "
                  "refined jointly" if args.crossover is None and args.tail_quantile is None else
                  "Poisson maximum likelihood on binned counts, crossover fixed",
        "max_force": args.max_force, "max_force_median": args.max_force_median,
        "left_out": int(len(force_all) - len(force)), "left_out_dead": int(with_dead.sum()),
        "classes": {}}
    for label, sample in samples.items():
        counts = np.histogram(sample, edges)[0]
        histograms[label] = (edges, counts / max(counts.sum(), 1) / np.diff(edges), len(sample))
        entry = stats.describe(sample)
        fits[label] = None
        if len(sample) >= args.min_count:
            try:
                fit = stats.fit_gauss_exp(sample, edges, args.crossover, args.tail_quantile)
                fits[label] = fit
                entry["fit"] = {k: v for k, v in fit.items() if k not in ("edges", "density")}
            except ValueError as error:
                entry["fit_error"] = str(error)
        else:
            entry["fit_error"] = f"fewer than --min-count {args.min_count} contacts"
        summary["classes"][label] = entry
        fit = fits[label]
        text = (f"a={fit['a']:.4g}/nN F0={fit['F0']:.4g} nN s={fit['s']:.4g} nN | b={fit['b']:.4g}/nN "
                f"F1={fit['F1']:.4g} nN | Fc={fit['crossover']:.4g} nN, tail {100 * fit['tail_fraction']:.1f}%"
                if fit else entry["fit_error"])
        print(f"{label:>12} (n = {len(sample)}): {text}")
    table = {"force_lo": edges[:-1], "force_hi": edges[1:]}
    table.update({f"density {label}": density for label, (_, density, _) in histograms.items()})
    for label, fit in fits.items():
        if fit:
            table[f"fit {label}"] = stats.gauss_exp_density(0.5 * (edges[1:] + edges[:-1]), fit)
    finish(args, draw.plot_forces(fits, histograms), table, summary)


# ---------------------------------------------------------------- growth

def run_growth(args):
    if (args.dump is None) == (args.log is None):
        raise ValueError("give either a per-bead DUMP or --log LOG --columns COL ...")
    if args.log:
        if not args.columns:
            raise ValueError("--log needs --columns naming the thermo columns that hold the counts")
        labels = args.labels or args.columns
        if len(labels) != len(args.columns):
            raise ValueError(f"--labels takes one name per column ({len(args.columns)})")
        data = dumps.join_runs(dumps.read_log(args.log), [args.time_column, *args.columns])
        axis = data[args.time_column]
        if args.time_column == "Time":  # LAMMPS's elapsed time, in the time unit (µs)
            time, time_label = axis, f"time ({UNITS['time']})"
        elif args.time_column == "Step":
            time, time_label = time_axis(axis, [], args.dt)
        else:
            time, time_label = axis, args.time_column
        time_label = args.time_label or time_label
        steps = data.get("Step", np.full(len(axis), np.nan))
        series = {label: (draw.class_colour(label, i), data[column])
                  for i, (label, column) in enumerate(zip(labels, args.columns))}
        source = {"log": args.log, "columns": dict(zip(labels, args.columns))}
    else:
        steps, times, per_frame, colours = [], [], [], {}
        for frame_cells in cells_of(args, args.dump, [args.alive] if args.alive else []):
            labels, frame_colours = classes_of(frame_cells, args.alive)
            colours.update(frame_colours)
            per_frame.append(dict(zip(*np.unique(labels, return_counts=True))) if len(labels) else {})
            steps.append(frame_cells.timestep)
            times.append(frame_cells.time)
        if not steps:
            raise ValueError(f"{args.dump}: no frame matches --frame {args.frame}")
        time, time_label = time_axis(steps, times, args.dt)
        names = sorted({label for counts in per_frame for label in counts}, key=lambda c: (c == "dead", c))
        series = {label: (colours[label], np.array([counts.get(label, 0) for counts in per_frame]))
                  for label in names}
        if len(names) > 1:
            series["all cells"] = ("black", np.sum([c for _, c in series.values()], axis=0))
        source = {"dump": args.dump}
        steps = np.array(steps)
    rate_unit = "1/µs" if time_label.startswith("time") else f"1/{time_label}"
    summary = {**source, "time_axis": time_label, "frames": len(time), "classes": {}}
    for label, (_, count) in series.items():
        rate = stats.growth_rate(time, count)
        summary["classes"][label] = {"first": float(count[0]), "last": float(count[-1]), "max": float(count.max()),
                                     "growth_rate": rate, "growth_rate_unit": rate_unit,
                                     "doubling": np.log(2) / rate if rate and rate > 0 else None,
                                     "doubling_unit": rate_unit[2:]}
    table = {"step": steps, "time": time}
    table.update({f"n {label}": count for label, (_, count) in series.items()})
    finish(args, draw.plot_growth(time, series, time_label, args.log_y), table, summary)


# ---------------------------------------------------------------- neighbours

def centroid_maps(args):
    """timestep -> (mols, centroids, periodic lengths) of the cells of --dump."""
    maps = {}
    for cells in cells_of(args, args.dump, frames="all"):
        box = None
        if cells.box is not None:
            box = tuple(float(length) if periodic else None
                        for length, periodic in zip(cells.box.lengths[:2], cells.box.periodic[:2]))
        maps[cells.timestep] = (cells.mol, cells.centroid, box)
    return maps


def run_neighbours(args):
    if args.interior is not None and not args.dump:
        raise ValueError("neighbours --interior needs --dump (the cells' centroids)")
    frames = contact_frames(args)
    centroids = centroid_maps(args) if args.interior is not None else None
    counts_by_label, colours = {"all": []}, {"all": "0.3"}
    for timestep, rows, types in frames:
        keep = rows["force"] > args.min_force if args.min_force is not None else np.ones(len(rows["i"]), bool)
        mols = None if types is None else np.array(sorted(types))
        mols, n = contacts.neighbour_counts(rows["i"][keep], rows["j"][keep], mols)
        if centroids is not None:
            cell_mols, xy, box = centroids[max(t for t in centroids if t <= timestep)]
            inside = contacts.interior_cells(cell_mols, xy, rows["i"][keep], rows["j"][keep],
                                             args.interior, box)
            interior = set(cell_mols[inside].tolist())
            chosen = np.array([m in interior for m in mols.tolist()], dtype=bool)
            mols, n = mols[chosen], n[chosen]
        counts_by_label["all"].append(n)
        if types is not None:
            cell_types = np.array([types[m] for m in mols.tolist()])
            for t in np.unique(cell_types):
                counts_by_label.setdefault(type_label(t), []).append(n[cell_types == t])
                colours[type_label(t)] = draw.type_colour(t)
    counts_by_label = {label: np.concatenate(parts) for label, parts in counts_by_label.items()}
    top = max((c.max() for c in counts_by_label.values() if len(c)), default=0)
    n = np.arange(top + 1)
    table = {"n": n}
    fractions, summary = {}, {"local": args.local, "dump": args.dump, "timesteps": [t for t, _, _ in frames],
                              "min_force": args.min_force, "interior_max_gap_deg": args.interior,
                              "classes": {}}
    for label, values in counts_by_label.items():
        histogram = np.bincount(values, minlength=top + 1)
        fraction = histogram / max(histogram.sum(), 1)
        table[f"count {label}"] = histogram
        table[f"fraction {label}"] = fraction
        fractions[label] = (colours[label], fraction)
        summary["classes"][label] = {"cells": int(len(values)),
                                     "mean": float(values.mean()) if len(values) else None,
                                     "fraction_hexagons": float(fraction[6]) if top >= 6 else 0.0,
                                     "counts": dict(zip(n.tolist(), histogram.tolist()))}
    finish(args, draw.plot_neighbours(n, fractions), table, summary)


# ---------------------------------------------------------------- orientation

def run_orientation(args):
    distance, angle, abs_cos, steps = [], [], [], []
    for cells in cells_of(args, args.dump):
        result = orientation.interface_angles(cells, args.type, args.other)
        keep = result["anisotropy"] >= args.min_anisotropy
        if args.max_distance is not None:
            keep &= result["distance"] <= args.max_distance
        distance.append(result["distance"][keep])
        angle.append(result["angle"][keep])
        abs_cos.append(result["abs_cos"][keep])
        steps.append(cells.timestep)
    if not steps:
        raise ValueError(f"{args.dump}: no frame matches --frame {args.frame}")
    distance, angle, abs_cos = map(np.concatenate, (distance, angle, abs_cos))
    if not len(distance):
        raise ValueError("no cells left to analyse (see --min-anisotropy, --max-distance)")
    bins = orientation.bin_by_distance(distance, angle, args.bin_width, args.max_distance)
    table = {"distance_lo": bins["lo"], "distance_hi": bins["hi"], "row": np.arange(len(bins["n"])) + 1,
             **{key: bins[key] for key in ("n", "mean_angle", "sem_angle", "mean_abs_cos", "order")}}
    summary = {"dump": args.dump, "timesteps": steps, "type": args.type, "other": args.other,
               "cells": int(len(angle)), "bin_width": args.bin_width, "distance_unit": UNITS["length"],
               "angle_unit": "degree", "convention": "0 = long axis perpendicular to the interface, 90 = parallel",
               "mean_angle": float(angle.mean()), "mean_abs_cos": float(abs_cos.mean()),
               "order": float(np.mean(np.cos(2 * np.radians(angle)))),
               "bins": {key: value for key, value in table.items()}}
    scale, unit = (0.1, "10 µm") if args.unit10 else (1.0, "µm")
    fig = draw.plot_orientation(distance, angle, bins, unit, scale, args.type)
    finish(args, fig, table, summary)


# the options that name a dump column
COLUMN_OPTIONS = {"color_by", "membrane", "alive", "cells", "force", "living", "columns"} | \
    {f"col_{role}" for role in tissue.ROLES}


def main(argv=None):
    """The command line: ``argv`` without the program name (default: sys.argv[1:]).
    Returns 0; option errors and analysis errors raise SystemExit with the message."""
    global draw, orientation, stats
    parser = build_parser()
    args = parser.parse_args(None if argv is None else [str(a) for a in argv])
    try:    # every column option also takes KIND:NAME (cell:alive, epicell2d.columns.resolve)
        for key, value in vars(args).items():
            if key in COLUMN_OPTIONS and value is not None:
                setattr(args, key, [columns.resolve(v) for v in value] if isinstance(value, list)
                        else columns.resolve(value))
    except KeyError as error:
        sys.exit(f"epicell-analyse {args.command}: {error.args[0]}")
    from .. import draw, orientation, stats
    try:
        args.run(args)
    except (ValueError, RuntimeError, OSError) as error:
        sys.exit(f"epicell-analyse {args.command}: {error}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

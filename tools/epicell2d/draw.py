# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Pictures of the tissue and of its distributions (matplotlib, no pyplot:
figures are drawn off-screen on the Agg canvas, so no display is needed).

Colours: type 1 (stiff) red, type 2 (soft) blue, dead cells grey; other
types take the next colours of matplotlib's tab10 cycle. Lengths are in µm,
or in units of 10 µm (``scale=0.1``) as in the paper's figures.
"""

import io
import shutil
import subprocess
from pathlib import Path

import numpy as np
from matplotlib import colormaps, colors
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import LineCollection, PolyCollection
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Rectangle

from .celltypes import SOFT, STIFF, type_name
from .stats import gauss_exp_density
from .tissue import ring_next

TYPE_COLOURS = {STIFF: "#d62728", SOFT: "#1f77b4"}
DEAD_COLOUR = "#9e9e9e"
CLASS_COLOURS = {"stiff": TYPE_COLOURS[STIFF], "soft": TYPE_COLOURS[SOFT], "stiff-stiff": TYPE_COLOURS[STIFF],
                 "stiff-soft": "#9467bd", "soft-soft": TYPE_COLOURS[SOFT], "all": "black", "dead": DEAD_COLOUR}
_OTHERS = ["#2ca02c", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"]


def type_colour(cell_type):
    cell_type = int(cell_type)
    return TYPE_COLOURS.get(cell_type, _OTHERS[cell_type % len(_OTHERS)])


def class_colour(label, index=0):
    return CLASS_COLOURS.get(label, _OTHERS[index % len(_OTHERS)])


def type_facecolours(types, alive=None):
    """(m, 4) RGBA per cell: by type, grey where ``alive`` is False."""
    rgba = np.array([colors.to_rgba(type_colour(t)) for t in types]).reshape(-1, 4)
    if alive is not None:
        rgba[~np.asarray(alive, bool)] = colors.to_rgba(DEAD_COLOUR)
    return rgba


def length_label(axis, scale):
    return f"{axis} (10 µm)" if scale == 0.1 else f"{axis} (µm)"


def figure(width=7.0, height=5.0):
    """A figure on an Agg canvas, with constrained layout."""
    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def draw_cells(ax, cells, values=None, alive=None, cmap="viridis", vmin=None, vmax=None, scale=1.0,
               edgecolor="black", linewidth=0.3, alpha=1.0):
    """Cells as filled polygons; returns the PolyCollection (one polygon per cell, in
    ``cells`` order).

    Without ``values`` the faces take the type colours (dead cells grey where
    ``alive`` is False). With ``values`` (m,) they are colour-mapped through
    ``cmap`` within [vmin, vmax] (dead cells grey) and the collection is a
    mappable for a colour bar.
    """
    polygons = [p * scale for p in cells.polygons]
    collection = PolyCollection(polygons, edgecolors=edgecolor, linewidths=linewidth, alpha=alpha)
    if values is None:
        collection.set_facecolor(type_facecolours(cells.type, alive))
    else:
        dead = np.zeros(len(values), bool) if alive is None else ~np.asarray(alive, bool)
        collection.set_array(np.ma.masked_where(dead, np.asarray(values, float)))
        collection.set_cmap(colormaps[cmap].with_extremes(bad=DEAD_COLOUR))
        collection.set_clim(vmin, vmax)
        collection.update_scalarmappable()
    ax.add_collection(collection)
    return collection


def mark_cells(ax, cells, mask, scale=1.0, size=12):
    """White dots (thin black rim, visible on pale faces too) at the centroids of
    the cells in ``mask``."""
    xy = cells.centroid[np.asarray(mask, bool)] * scale
    return ax.scatter(xy[:, 0], xy[:, 1], s=size, c="white", edgecolors="black", linewidths=0.4, zorder=3)


def draw_membranes(ax, cells, values, vmin=None, vmax=None, cmap="RdBu_r", scale=1.0, linewidth=1.2):
    """Membranes as line segments, bead i -> i+1 of each ring (bond i),
    coloured by the mean of the per-bead ``values`` (N,) of its two beads: a
    per-bead strain such as compute epicell/strain's is the mean of the bead's
    two bonds, so this centres the colour on the bond. The colour map is
    diverging and centred at 0; the limits default to ±max|value|. Returns the
    LineCollection."""
    nxt = ring_next(cells.start, cells.nbeads)
    segments = np.stack([cells.xy, cells.xy[nxt]], axis=1) * scale
    values = np.asarray(values, float)
    values = 0.5 * (values + values[nxt])
    top = np.nanmax(np.abs(values)) if len(values) and np.isfinite(values).any() else 1.0
    top = top if top > 0 else 1.0
    vmin = -top if vmin is None else vmin
    vmax = top if vmax is None else vmax
    if not vmin < 0 < vmax:
        raise ValueError(f"a colour scale centred at 0 needs vmin < 0 < vmax, got {vmin}, {vmax}")
    collection = LineCollection(segments, array=values, cmap=cmap, linewidths=linewidth,
                                norm=colors.TwoSlopeNorm(0.0, vmin, vmax), capstyle="round")
    ax.add_collection(collection)
    return collection


def tissue_limits(cells, pad=0.02):
    """(xlo, xhi, ylo, yhi) holding the box (its periodic dimensions) and all beads."""
    lo, hi = cells.xy.min(axis=0), cells.xy.max(axis=0)
    if cells.box is not None:
        periodic = cells.box.periodic[:2]
        lo = np.where(periodic, np.minimum(lo, cells.box.lo[:2]), lo)
        hi = np.where(periodic, np.maximum(hi, cells.box.hi[:2]), hi)
    margin = pad * (hi - lo).max()
    return lo[0] - margin, hi[0] + margin, lo[1] - margin, hi[1] + margin


def snapshot(cells, color_by=None, label=None, vmin=None, vmax=None, cmap=None, membrane=None,
             alive=None, mark_type=None, scale=1.0, limits=None, title=None, width=7.0):
    """Figure of one frame's cells.

    ``color_by`` (m,) per-cell values -> colour-mapped faces with a colour bar
    labelled ``label``; ``membrane`` (N,) per-bead values -> membranes coloured
    on a diverging scale centred at 0 over pale type-coloured faces; neither
    -> faces by type with a legend. ``mark_type`` puts white dots on the
    centroids of that type's cells. ``limits`` (xlo, xhi, ylo, yhi) in µm
    (default: ``tissue_limits``). Returns (figure, face collection).
    """
    xlo, xhi, ylo, yhi = tissue_limits(cells) if limits is None else limits
    aspect = (yhi - ylo) / max(xhi - xlo, 1e-12)
    colourbar = color_by is not None or membrane is not None
    legend = color_by is None or alive is not None and not np.all(alive)
    height = (width - (1.3 if colourbar else 0.6)) * aspect + 0.9
    fig = figure(width, float(np.clip(height, 2.5, 12.0)))
    ax = fig.add_subplot()
    if membrane is not None:
        faces = draw_cells(ax, cells, alive=alive, scale=scale, alpha=0.25, linewidth=0.0)
        lines = draw_membranes(ax, cells, membrane, vmin, vmax, cmap or "RdBu_r", scale)
        fig.colorbar(lines, ax=ax, label=label or "membrane value", shrink=0.85)
    elif color_by is not None:
        faces = draw_cells(ax, cells, values=color_by, alive=alive, cmap=cmap or "viridis", vmin=vmin,
                           vmax=vmax, scale=scale)
        fig.colorbar(faces, ax=ax, label=label or "cell value", shrink=0.85,
                     extend=_extend(color_by, vmin, vmax))
    else:
        faces = draw_cells(ax, cells, alive=alive, scale=scale)
    if legend:
        # faces keep their type colours unless coloured by value; dead cells are grey in every mode
        _type_legend(ax, cells, alive, types_shown=color_by is None)
    if mark_type is not None:
        mark_cells(ax, cells, cells.type == mark_type, scale)
    if cells.box is not None and cells.box.periodic[:2].any() and not np.any(cells.box.tilt):
        lo, length = cells.box.lo[:2] * scale, cells.box.lengths[:2] * scale
        ax.add_patch(Rectangle(lo, *length, fill=False, ls="--", lw=0.6, ec="0.4", zorder=4))
    ax.set_xlim(xlo * scale, xhi * scale)
    ax.set_ylim(ylo * scale, yhi * scale)
    ax.set_aspect("equal")
    ax.set_xlabel(length_label("x", scale))
    ax.set_ylabel(length_label("y", scale))
    if title:
        ax.set_title(title, loc="left")
    return fig, faces


def _extend(values, vmin, vmax):
    """Colour-bar arrows for values beyond the limits (by more than rounding,
    so that a movie's bar does not flicker)."""
    values = np.asarray(values, float)
    slack = 1e-9 * max(abs(vmin or 0.0), abs(vmax or 0.0), 1e-300)
    below = vmin is not None and np.nanmin(values) < vmin - slack
    above = vmax is not None and np.nanmax(values) > vmax + slack
    return {(False, False): "neither", (True, False): "min", (False, True): "max"}.get((below, above), "both")


def _type_legend(ax, cells, alive, types_shown):
    handles = [] if not types_shown else [Patch(color=type_colour(t), label=f"type {t} ({type_name(t)})")
                                    for t in np.unique(cells.type)]
    if alive is not None and not np.all(alive):
        handles.append(Patch(color=DEAD_COLOUR, label="dead"))
    # above the axes, right of the title: a legend on the tissue would hide cells
    ax.legend(handles=handles, loc="lower right", bbox_to_anchor=(1.0, 1.0), ncol=len(handles),
              fontsize="small", frameon=False, borderaxespad=0.2)


def write_figure(fig, path, dpi=200):
    """Save as PNG, PDF, SVG ... by the file extension; a PNG as a 256-colour palette
    image (save_png)."""
    if Path(path).suffix.lower() == ".png":
        save_png(fig, path, dpi)
    else:
        fig.savefig(path, dpi=dpi)


def save_png(fig, path, dpi=200):
    """A figure as a PNG of at most 256 colours, without dithering: the plots' flat colours,
    lines and text stay exact, and the file is about a third of matplotlib's RGBA one."""
    buffer = io.BytesIO()
    fig.savefig(buffer, dpi=dpi, format="png")
    buffer.seek(0)
    shrink_png(buffer, path)


def shrink_png(source, path):
    """Re-encodes a PNG (a path or file object) as a 256-colour palette image at `path`
    (Pillow, which matplotlib brings; without it the file is copied as it is)."""
    try:
        from PIL import Image
    except ImportError:    # pragma: no cover - matplotlib depends on Pillow
        data = source.read() if hasattr(source, "read") else Path(source).read_bytes()
        Path(path).write_bytes(data)
        return
    from PIL import features
    with Image.open(source) as image:
        rgb = image.convert("RGB")
    # libimagequant (in Debian's Pillow) keeps colour bars smooth; median cut bands them
    method = (Image.Quantize.LIBIMAGEQUANT if features.check_feature("libimagequant")
              else Image.Quantize.MEDIANCUT)
    quantized = rgb.quantize(colors=256, method=method, dither=Image.Dither.NONE)
    quantized.save(path, format="PNG", optimize=True)


def ffmpeg_path():
    path = shutil.which("ffmpeg")
    if path is None:
        raise RuntimeError("ffmpeg was not found on PATH, so no movie can be written "
                           "(install it, e.g. apt-get install ffmpeg, or write single frames with --frame)")
    return path


def write_movie(path, figures, fps=10, dpi=150):
    """Encode the figures of an iterable (all of one size) into a movie with
    ffmpeg, frames piped as raw RGBA. Returns the number of frames."""
    command = None
    count = 0
    process = None
    try:
        for fig in figures:
            fig.set_dpi(dpi)
            fig.canvas.draw()
            rgba = np.asarray(fig.canvas.buffer_rgba())
            if process is None:
                height, width = rgba.shape[:2]
                command = [ffmpeg_path(), "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba",
                           "-s", f"{width}x{height}", "-r", str(fps), "-i", "-",
                           # H.264 in yuv420p (what players expect) needs even sizes
                           "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"]
                if Path(path).suffix.lower() in (".mp4", ".mov", ".m4v", ".mkv"):
                    command += ["-pix_fmt", "yuv420p"]
                process = subprocess.Popen(command + [str(path)], stdin=subprocess.PIPE)
            elif rgba.shape[:2] != (height, width):
                raise ValueError(f"movie frame {count} is {rgba.shape[1]}x{rgba.shape[0]}, "
                                 f"the first was {width}x{height}")
            process.stdin.write(rgba.tobytes())
            count += 1
    finally:
        if process is not None:
            process.stdin.close()
            if process.wait() != 0:
                raise RuntimeError(f"ffmpeg failed ({' '.join(command)})")
    return count


def histogram_axes(fig, xlabel, ylabel, log=False):
    ax = fig.add_subplot()
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if log:
        ax.set_yscale("log")
    return ax


def plot_areas(edges, counts, collapsed=None, density=False):
    """Area histograms, ``counts``: dict label -> (type or None, counts)."""
    fig = figure(6.0, 4.2)
    ylabel = "probability density (1/µm²)" if density else "number of cells"
    ax = histogram_axes(fig, "cell area (µm²)", ylabel)
    width = np.diff(edges)
    for index, (label, (cell_type, count)) in enumerate(counts.items()):
        total = count.sum()
        height = count / (total * width) if density and total else count
        colour = type_colour(cell_type) if cell_type is not None else class_colour(label, index)
        ax.stairs(height, edges, label=f"{label} (n = {total})", color=colour, lw=1.5)
    if collapsed is not None:
        ax.axvline(collapsed, color="0.5", ls=":", lw=1, label=f"collapsed below {collapsed:g} µm²")
    ax.set_xlim(edges[0], edges[-1])
    ax.set_ylim(bottom=0)
    # above the axes: the two peaks can be anywhere
    ax.legend(fontsize="small", loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=2, frameon=False)
    return fig


def plot_forces(fits, samples):
    """P(F) per contact class: histogram density (points) and the fitted
    core and tail (lines), linear and logarithmic. ``fits``: dict label ->
    fit dict of ``stats.fit_gauss_exp`` (or None when it could not be fitted);
    ``samples``: dict label -> (edges, density, number of contacts)."""
    fig = figure(10.0, 4.2)
    axes = fig.subplots(1, 2)
    for ax, log in zip(axes, (False, True)):
        for index, (label, (edges, density, count)) in enumerate(samples.items()):
            colour = class_colour(label, index)
            centres = 0.5 * (edges[1:] + edges[:-1])
            shown = density > 0 if log else np.ones(len(density), bool)
            ax.plot(centres[shown], density[shown], "o", ms=2.5, color=colour, alpha=0.6,
                    label=f"{label} (n = {count})")
            fit = fits.get(label)
            if fit:
                grid = np.linspace(edges[0], edges[-1], 600)
                ax.plot(grid, gauss_exp_density(grid, fit), "-", lw=1.2, color=colour)
                ax.axvline(fit["crossover"], color=colour, ls=":", lw=0.8)
        ax.set_xlabel("contact force F (nN)")
        ax.set_ylabel("P(F) (1/nN)")
        if log:
            ax.set_yscale("log")
            # the data set the range: a steep fitted tail must not stretch it to 1e-300
            positive = [d[d > 0] for _, d, _ in samples.values() if np.any(d > 0)]
            if positive:
                low = min(p.min() for p in positive)
                ax.set_ylim(low / 10.0, 2.0 * max(p.max() for p in positive))
            ax.set_title("log scale: exponential tail is a line", fontsize="small")
        else:
            ax.set_ylim(bottom=0)
            ax.set_title("points: data; lines: Gaussian core + exponential tail (dotted: Fc)",
                         fontsize="small")
    axes[0].legend(fontsize="small")
    return fig


def plot_growth(time, counts, time_label, log=False):
    """N(t) per label, ``counts``: dict label -> (colour, (k,) counts)."""
    fig = figure(6.0, 4.2)
    ax = histogram_axes(fig, time_label, "number of cells", log)
    for label, (colour, count) in counts.items():
        ax.plot(time, count, "-o", ms=2.5, lw=1.3, color=colour, label=label)
    if not log:
        ax.set_ylim(bottom=0)
    ax.legend(fontsize="small", loc="best")
    return fig


def plot_neighbours(n, fractions):
    """Fraction of cells with n neighbours, grouped bars; ``fractions``: dict
    label -> (colour, fraction per n)."""
    fig = figure(6.0, 4.2)
    ax = histogram_axes(fig, "number of neighbouring cells n", "fraction of cells")
    width = 0.8 / max(len(fractions), 1)
    for index, (label, (colour, fraction)) in enumerate(fractions.items()):
        ax.bar(n + (index - 0.5 * (len(fractions) - 1)) * width, fraction, width, color=colour, label=label)
    ax.set_xticks(n)
    ax.legend(fontsize="small")
    return fig


def plot_orientation(distance, angle, bins, x_unit, x_scale, cell_type):
    """Angle of each cell's long axis to the interface normal against its
    distance from the interface (points), with the per-bin mean ± s.e.m."""
    fig = figure(6.0, 4.2)
    ax = histogram_axes(fig, f"distance from the interface ({x_unit})",
                        "angle to interface normal (°)\n0° = long axis perpendicular to interface")
    ax.plot(distance * x_scale, angle, ".", ms=3, color="0.6", alpha=0.6, label=f"type {cell_type} cells")
    centre = 0.5 * (bins["lo"] + bins["hi"]) * x_scale
    shown = bins["n"] > 0
    ax.errorbar(centre[shown], bins["mean_angle"][shown], yerr=np.nan_to_num(bins["sem_angle"][shown]),
                fmt="o-", color=type_colour(cell_type), capsize=3, label="mean per bin ± s.e.m.")
    ax.axhline(45.0, color="0.3", ls=":", lw=1, label="random orientation (45°)")
    ax.set_ylim(0, 90)
    ax.set_yticks(np.arange(0, 91, 15))
    ax.set_xlim(left=0)
    # above the axes: inside, it would hide the points of some bin
    ax.legend(fontsize="small", loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=3, frameon=False)
    return fig

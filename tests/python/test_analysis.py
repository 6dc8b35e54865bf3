# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Analyses of tools/epicell2d on synthetic data built with known answers:
the Gaussian-core + exponential-tail fit of P(F), the snapshot drawing (one
polygon per cell, colours by class), the long-axis and interface-orientation
analysis, and the small statistics helpers."""

import warnings

import numpy as np
import pytest
from matplotlib import colors

import synthetic
from epicell2d import cells, dumps, draw, orientation, stats, tissue

F0, S, F1, FC = 40.0, 10.0, 25.0, 55.0
# the continuous density (stats module docstring): the core up to FC, 1.5 s above F0
G_FC = np.exp(-0.5 * ((FC - F0) / S) ** 2)
TAIL = synthetic.gauss_exp_tail_share(F0, S, F1, FC)


def force_samples(seed, count=20000):
    return synthetic.gauss_exp_samples(np.random.default_rng(seed), count, F0, S, F1, FC)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_fit_recovers_core_and_tail(seed):
    fit = stats.fit_gauss_exp(force_samples(seed))
    assert fit["F0"] == pytest.approx(F0, rel=0.05)
    assert fit["s"] == pytest.approx(S, rel=0.05)
    assert fit["F1"] == pytest.approx(F1, rel=0.05)
    assert fit["crossover"] == pytest.approx(FC, rel=0.05)
    assert fit["tail_fraction"] == pytest.approx(TAIL, rel=0.05)
    # density amplitudes: the tail's share over F1 at FC, and the core meets it there
    assert fit["b"] * np.exp(-fit["crossover"] / fit["F1"]) == pytest.approx(TAIL / F1, rel=0.1)
    assert fit["a"] * G_FC == pytest.approx(TAIL / F1, rel=0.1)
    assert fit["n"] == 20000


def test_fit_with_fixed_crossover_or_quantile():
    samples = force_samples(5)
    at_fc = stats.fit_gauss_exp(samples, crossover=FC)
    assert at_fc["crossover"] == FC
    # the tail above its 85% quantile (inside the exponential part) is exponential with the same F1
    above = stats.fit_gauss_exp(samples, tail_quantile=0.85)
    assert above["crossover"] == pytest.approx(np.quantile(samples, 0.85))
    assert above["tail_fraction"] == pytest.approx(0.15, abs=0.001)
    assert above["F1"] == pytest.approx(F1, rel=0.05)
    assert at_fc["F1"] == pytest.approx(F1, rel=0.05)
    assert at_fc["F0"] == pytest.approx(F0, rel=0.05)
    assert at_fc["s"] == pytest.approx(S, rel=0.05)


def test_fit_density_matches_histogram():
    fit = stats.fit_gauss_exp(force_samples(3))
    centres = 0.5 * (fit["edges"][1:] + fit["edges"][:-1])
    model = stats.gauss_exp_density(centres, fit)
    big = fit["density"] > 0.005
    np.testing.assert_allclose(model[big], fit["density"][big], rtol=0.25)
    assert np.sum(fit["density"] * np.diff(fit["edges"])) == pytest.approx(1.0)


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_fit_of_a_small_monotone_sample_stays_finite(seed):
    """A few hundred contacts of a class whose histogram only falls (no core peak),
    as the stiff-soft class of a small tumour: the core's peak stays within a span
    of its bins, every number finite, no overflow on the way."""
    rng = np.random.default_rng(seed)
    samples = rng.exponential(60.0, 206)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fit = stats.fit_gauss_exp(samples)
    span = fit["edges"][-1] - fit["edges"][0]
    assert fit["edges"][0] - span <= fit["F0"] <= fit["edges"][-1]
    assert 0.5 * fit["bin_width"] <= fit["s"] <= 2 * span
    assert all(np.isfinite(fit[k]) for k in ("a", "F0", "s", "b", "F1", "crossover", "deviance"))
    # the fitted density still describes the sample: it integrates to about one
    grid = np.linspace(fit["edges"][0], fit["edges"][-1], 20001)
    assert np.trapz(stats.gauss_exp_density(grid, fit), grid) == pytest.approx(1.0, abs=0.1)


@pytest.mark.parametrize("seed", [0, 1])
def test_the_fitted_density_is_continuous_at_the_crossover(seed):
    """No jump where the tail takes over, on a sample whose halves were fitted apart."""
    for samples in (force_samples(seed), np.random.default_rng(seed).exponential(60.0, 3000)):
        fit = stats.fit_gauss_exp(samples)
        fc, eps = fit["crossover"], 1e-9 * max(fit["crossover"], 1.0)
        below, above = stats.gauss_exp_density([fc - eps, fc + eps], fit)
        assert above == pytest.approx(below, rel=1e-6)


def test_fit_refuses_too_few_bins():
    with pytest.raises(ValueError, match="non-empty bins"):
        stats.fit_gauss_exp([1.0, 1.0, 2.0])


def test_bin_edges_cover_samples():
    samples = np.array([0.5, 3.0, 7.25, 10.0])
    edges = stats.bin_edges(samples, width=2.5)
    assert edges[0] == 0 and edges[-1] >= 10.0
    np.testing.assert_allclose(np.diff(edges), 2.5)
    assert np.histogram(samples, edges)[0].sum() == 4


def test_growth_rate_and_peaks():
    t = np.linspace(0, 100, 11)
    assert stats.growth_rate(t, 5 * np.exp(0.02 * t)) == pytest.approx(0.02)
    values = np.r_[np.full(10, 21.0), np.full(30, 95.0)]
    edges = np.arange(0, 121, 2.0)
    assert stats.histogram_peak(values, edges, above=50) == 95.0
    assert stats.histogram_peak(values, edges, below=50) == 21.0


# ------------------------------------------------------------------ drawing

def frame_of(rings, types, box=(0, 60, 0, 60), extra=None, flags="pp pp pp"):
    columns = synthetic.bead_columns(rings, types, box, extra=extra)
    lo, hi = np.array(box[0::2] + (-0.5,), float), np.array(box[1::2] + (0.5,), float)
    periodic = np.array([f == "pp" for f in flags.split()])
    return dumps.Frame(0, dumps.Box(lo, hi, periodic, np.zeros(3)), columns, "atoms", 0)


def four_cells(alive=(1, 1, 1, 0)):
    rings = list(cells.rings(24, 4.0, [[10, 10], [20, 10], [10, 20], [20, 20]]))
    frame = frame_of(rings, [1, 2, 1, 2], extra={"v_alive": alive, "c_cell[8]": [0.0, 50.0, 100.0, 150.0]})
    return tissue.build_cells(frame, average=["v_alive", "c_cell[8]"])


def test_snapshot_one_polygon_per_cell_coloured_by_type():
    built = four_cells()
    alive = tissue.alive_mask(built, "v_alive")
    fig, faces = draw.snapshot(built, alive=alive)
    assert len(faces.get_paths()) == 4
    expected = [draw.TYPE_COLOURS[1], draw.TYPE_COLOURS[2], draw.TYPE_COLOURS[1], draw.DEAD_COLOUR]
    np.testing.assert_allclose(faces.get_facecolors(), [colors.to_rgba(c) for c in expected])
    # each path is its cell's ring
    for path, ring in zip(faces.get_paths(), built.polygons):
        np.testing.assert_allclose(path.vertices[:len(ring)], ring)


def test_snapshot_by_value_maps_the_colour_scale():
    built = four_cells(alive=(1, 1, 1, 1))
    fig, faces = draw.snapshot(built, color_by=built.values["c_cell[8]"], label="mean contact force (nN)",
                               vmin=0, vmax=150, mark_type=1, scale=0.1)
    viridis = draw.colormaps["viridis"]
    np.testing.assert_allclose(faces.get_facecolors(), viridis(np.array([0, 50, 100, 150]) / 150.0))
    colourbar = fig.axes[1]
    assert colourbar.get_ylabel() == "mean contact force (nN)"
    assert fig.axes[0].get_xlabel() == "x (10 µm)"
    marks = fig.axes[0].collections[1]
    np.testing.assert_allclose(marks.get_offsets(), built.centroid[built.type == 1] * 0.1)


def test_membranes_diverging_around_zero():
    built = four_cells()
    strain = np.linspace(-0.02, 0.05, len(built.xy))
    ax = draw.figure().add_subplot()
    lines = draw.draw_membranes(ax, built, strain)
    segments = lines.get_segments()
    assert len(segments) == len(built.xy)
    # segment k joins bead k to the next bead of its ring (the last closes the ring),
    # coloured by the mean of its two beads
    nxt = tissue.ring_next(built.start, built.nbeads)
    first, last = built.start[1], built.start[1] + built.nbeads[1] - 1
    assert nxt[last] == first
    np.testing.assert_allclose(segments[last], built.xy[[last, first]])
    expected = 0.5 * (strain + strain[nxt])
    np.testing.assert_allclose(lines.get_array(), expected)
    top = np.abs(expected).max()
    assert lines.norm(0.0) == pytest.approx(0.5)
    assert lines.norm(top) == pytest.approx(1.0) and lines.norm(-top) == pytest.approx(0.0)


def test_picture_written_by_extension(tmp_path):
    fig, _ = draw.snapshot(four_cells())
    for name in ("cells.png", "cells.pdf"):
        draw.write_figure(fig, tmp_path / name)
    assert (tmp_path / "cells.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "cells.pdf").read_bytes()[:4] == b"%PDF"


# ------------------------------------------------------------------ orientation

def interface_tissue(tilt_degrees, shift=0.0, box=(0, 200, -10, 90), flags="pp ff pp"):
    """A straight interface along y = 0 made of type-1 squares, and three rows
    of type-2 ellipses above it whose long axes make ``tilt_degrees`` with the
    interface normal (+y)."""
    squares = [synthetic.rectangle(x, -10.0, 10.0, 10.0, 0.25) for x in np.arange(0, 200, 10.0)]
    angle = np.pi / 2 - np.radians(tilt_degrees)
    ellipses = [synthetic.ellipse(80, 4.5, 2.5, angle, (x, y)) for y in (8.0, 18.0, 28.0)
                for x in np.arange(40, 161, 12.0)]
    rings = [r + [0.0, shift] for r in squares + ellipses]
    return tissue.build_cells(frame_of(rings, [1] * len(squares) + [2] * len(ellipses), box, flags=flags))


@pytest.mark.parametrize("tilt", [0.0, 30.0, -30.0, 60.0, 90.0])
def test_orientation_recovers_the_built_angle(tilt):
    result = orientation.interface_angles(interface_tissue(tilt), cell_type=2)
    assert len(result["angle"]) == 33
    assert np.mean(result["angle"]) == pytest.approx(abs(tilt), abs=2.0)
    np.testing.assert_allclose(result["normal"], [[0.0, 1.0]] * 33, atol=1e-9)
    np.testing.assert_allclose(np.sort(np.unique(np.round(result["distance"], 6))), [8.0, 18.0, 28.0])
    assert np.all(result["anisotropy"] > 0.4)
    bins = orientation.bin_by_distance(result["distance"], result["angle"], 10.0)
    np.testing.assert_array_equal(bins["n"][:3], [11, 11, 11])
    np.testing.assert_allclose(bins["mean_angle"][:3], abs(tilt), atol=2.0)
    np.testing.assert_allclose(bins["mean_abs_cos"][:3], np.cos(np.radians(tilt)), atol=0.03)


def test_orientation_sees_the_interface_across_a_periodic_boundary():
    """Interface near the top of a y-periodic box, cells just above the bottom:
    the nearest interface is through the boundary, 8 µm below each cell."""
    built = interface_tissue(30.0, shift=-75.0, box=(0, 200, -85, 15), flags="pp pp pp")
    result = orientation.interface_angles(built, cell_type=2, other_types=[1])
    row = result["distance"] < 10
    np.testing.assert_allclose(result["distance"][row], 8.0, atol=1e-6)
    np.testing.assert_allclose(result["normal"][row], [[0.0, 1.0]] * row.sum(), atol=1e-6)
    assert np.mean(result["angle"]) == pytest.approx(30.0, abs=2.0)


def test_long_axis_of_an_ellipse():
    ring = synthetic.ellipse(200, 6.0, 2.0, np.radians(25.0), (5.0, 5.0))
    built = tissue.build_cells(frame_of([ring], [2]))
    angle, anisotropy = orientation.long_axes(built)
    assert np.degrees(angle[0]) == pytest.approx(25.0, abs=0.1)
    # second moments of an ellipse: pi a b (a^2, b^2) / 4 -> anisotropy (a^2 - b^2)/(a^2 + b^2)
    assert anisotropy[0] == pytest.approx((36 - 4) / (36 + 4), rel=1e-3)
    ixx, iyy, _ = tissue.second_moments(tissue.build_cells(frame_of([synthetic.ellipse(400, 6, 2, 0, (5, 5))],
                                                                    [2])))[0]
    assert ixx == pytest.approx(np.pi * 6 * 2 * 36 / 4, rel=1e-3)
    assert iyy == pytest.approx(np.pi * 6 * 2 * 4 / 4, rel=1e-3)


def test_mitotic_index_of_exponential_growth():
    # N = N0 2^(t/T) and every division adds one cell: D = N - N0, so the share of
    # cells that divided in the last w is 1 - 2^(-w/T) at every time
    t = np.linspace(0.0, 400.0, 801)
    doubling, w = 40.0, 2.0
    n = 12 * 2 ** (t / doubling)
    index = stats.mitotic_index(t, n - 12, n, w)
    assert np.isnan(index[t < w]).all()
    np.testing.assert_allclose(index[t >= w], 1 - 2 ** (-w / doubling), rtol=1e-4)
    # no division, no index; a dead tissue gives NaN, not a division by zero
    assert np.all(stats.mitotic_index(t, np.zeros_like(t), n, w)[t >= w] == 0)
    assert np.isnan(stats.mitotic_index(t, np.zeros_like(t), np.zeros_like(t), w)).all()


def test_pictures_are_saved_as_exact_palette_pngs(tmp_path):
    """draw.write_figure stores a PNG as a palette image of at most 256 colours (a third of
    matplotlib's RGBA file, so that committed pictures stay small); flat colours, such as
    the cell types', come out exactly."""
    from PIL import Image
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle
    fig = Figure(figsize=(2, 2))
    ax = fig.add_axes([0, 0, 1, 1])
    ax.add_patch(Rectangle((0, 0), 0.5, 1, color=(1.0, 0.0, 0.0)))
    ax.set_axis_off()
    path = tmp_path / "flat.png"
    draw.write_figure(fig, path, dpi=50)
    with Image.open(path) as image:
        assert image.mode == "P"
        rgb = image.convert("RGB")
        assert rgb.getpixel((10, 50)) == (255, 0, 0)
        assert rgb.getpixel((90, 50)) == (255, 255, 255)

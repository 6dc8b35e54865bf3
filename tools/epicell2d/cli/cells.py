# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Write LAMMPS input files of EpiCell2D ring cells (units micro: µm, pg).

  epicell-cells molecule [options]   molecule template of one ring cell
  epicell-cells data --layout L ...  data file of many cells (atom_style bond)

Within every cell, bead tags are consecutive and increase counter-clockwise
(one wrap-around from the last bead back to the first); molecule ID = cell.
"""

import argparse
import shlex
import sys

import numpy as np

from .. import cells, lammpsio


def add_ring_options(parser):
    parser.add_argument("--n", type=int, default=76, help="beads per cell (default: 76)")
    parser.add_argument("--radius", type=float, default=4.0, help="rest radius R0 in µm (default: 4.0)")
    parser.add_argument("--cell-mass", type=float, default=1000.0,
                        help="cell mass in pg, split evenly over the beads (default: 1000)")
    parser.add_argument("-o", "--output", default="-", help="output file (default: standard output)")


def region(text):
    if text == "box":
        return ("box", None)
    kind, _, value = text.partition(":")
    try:
        if kind == "disc" and float(value) > 0:
            return ("disc", float(value))
    except ValueError:
        pass
    raise argparse.ArgumentTypeError(f"'{text}' is neither disc:R (R > 0, µm) nor box")


def build_parser():
    parser = argparse.ArgumentParser(prog="epicell-cells", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    commands = parser.add_subparsers(dest="command", required=True, metavar="{molecule,data}")

    mol = commands.add_parser(
        "molecule", help="molecule template of one ring cell",
        description="Write a LAMMPS molecule template of one ring cell centred at the origin: bead i "
                    "at angle 2*pi*(i-1)/N, counter-clockwise; bond i joins bead i -> i+1 (mod N). "
                    "Use with create_box ... extra/bond/per/atom 2 extra/special/per/atom 6.")
    add_ring_options(mol)
    mol.set_defaults(run=run_molecule)
    mol.add_argument("--type", type=int, default=1, help="atom type of every bead (default: 1)")
    mol.add_argument("--bond-type", type=int, help="bond type (default: the cell type)")
    mol.add_argument("--special", action="store_true",
                     help="write Special Bond Counts/Special Bonds (ring neighbours at distance 1, 2, 3 "
                          "as 1-2, 1-3, 1-4) instead of letting LAMMPS generate them")

    data = commands.add_parser(
        "data", help="data file of many ring cells (atom_style bond)",
        description="Write a LAMMPS data file (atom_style bond, columns atom-ID molecule-ID atom-type "
                    "x y z ix iy iz) of ring cells: molecule ID = cell index, bond type = cell type "
                    "(1 stiff, 2 soft), each ring rotated at random so beads of neighbours do not line up.")
    add_ring_options(data)
    # the data parser itself travels along so that option errors print its usage
    data.set_defaults(run=run_data, subparser=data)
    data.add_argument("--layout", choices=["single", "random", "cluster", "band", "pair"],
                      default="single",
                      help="single: one cell at the centre; random: --count cells at random in --region; "
                           "cluster: hexagonal patch of --count cells with a --cluster tumour; "
                           "band: --rows rows of --columns cells, the --band middle rows soft (straight "
                           "stiff/soft interfaces along x; with --wrap and a box --columns spacings wide, "
                           "periodic along x); "
                           "pair: two cells --separation apart along x (default: single)")
    data.add_argument("--count", type=int, help="number of cells (random, cluster)")
    data.add_argument("--fraction-soft", type=float, default=0.5,
                      help="random: fraction of soft (type 2) cells, exactly round(f*count) (default: 0.5)")
    data.add_argument("--region", type=region,
                      help="random: disc:R (disc of radius R µm on the centre) or box (the whole --box)")
    data.add_argument("--min-gap", type=float, default=0.5,
                      help="random, cluster, band: gap in µm between neighbouring rest circles (default: 0.5)")
    data.add_argument("--cluster", type=int, metavar="K",
                      help="cluster: the K cells nearest the centre are type 2 (tumour), the rest type 1")
    data.add_argument("--columns", type=int, help="band: cells per row")
    data.add_argument("--rows", type=int, help="band: rows of cells")
    data.add_argument("--band", type=int, help="band: soft rows in the middle (rows - band even)")
    data.add_argument("--swap-types", action="store_true", help="cluster: tumour type 1 in a type 2 matrix")
    data.add_argument("--separation", type=float, help="pair: centre distance in µm")
    data.add_argument("--types", type=int, nargs="+", default=[1], metavar="T",
                      help="single, pair: cell type, one for all cells or one per cell (default: 1)")
    data.add_argument("--center", type=float, nargs=2, metavar=("X", "Y"),
                      help="centre of the layout in µm (default: box centre, or the origin without --box)")
    data.add_argument("--box", type=float, nargs=4, metavar=("XLO", "XHI", "YLO", "YHI"),
                      help="box bounds in µm (default: square on the centre enclosing the cells plus --margin)")
    data.add_argument("--margin", type=float, default=20.0,
                      help="space in µm between the cells and the default box (default: 20)")
    data.add_argument("--wrap", action="store_true",
                      help="periodic box: fold beads into the box with image flags, cells contiguous when "
                           "unwrapped (default: every bead must lie inside the box)")
    data.add_argument("--ntypes", type=int, default=2, help="atom types in the box (default: 2)")
    data.add_argument("--nbondtypes", type=int, help="bond types in the box (default: --ntypes)")
    data.add_argument("--angles", action="store_true",
                      help="also a ring angle per bead, prev-bead-next, angle type = cell type: a bending "
                           "term of LAMMPS's angle styles (read with atom_style angle)")
    data.add_argument("--seed", type=int, default=1, help="random seed for placement and ring phases (default: 1)")
    return parser


def output(path):
    return sys.stdout if path == "-" else path


def run_molecule(args, source):
    lammpsio.write_molecule(output(args.output), n=args.n, radius=args.radius, cell_type=args.type,
                            bond_type=args.bond_type, cell_mass=args.cell_mass, special=args.special,
                            source=source)


def layout(args, parser, center, rng):
    """Centres and types of the cells the options ask for."""
    needs = {"random": ("count", "region"), "cluster": ("count", "cluster"),
             "band": ("columns", "rows", "band"), "pair": ("separation",)}
    missing = [f"--{name}" for name in needs.get(args.layout, ()) if getattr(args, name) is None]
    if missing:
        parser.error(f"--layout {args.layout} needs {' and '.join(missing)}")
    if args.layout == "random":
        kind, radius = args.region
        if kind == "box" and args.box is None:
            parser.error("--region box needs --box: the cells cannot size the box they are placed in")
        where = {"disc": (*center, radius)} if kind == "disc" else {"box": args.box}
        return cells.place_random(args.count, args.radius, fraction_soft=args.fraction_soft,
                                  min_gap=args.min_gap, seed=rng, periodic=args.wrap and kind == "box",
                                  **where)
    if args.layout == "cluster":
        return cells.place_cluster(args.count, args.radius, args.cluster, min_gap=args.min_gap,
                                   center=center, swap_types=args.swap_types)
    if args.layout == "band":
        return cells.place_band(args.columns, args.rows, args.band, args.radius, min_gap=args.min_gap,
                                center=center)
    centres = cells.place_pair(args.separation, center) if args.layout == "pair" else center[None, :]
    if len(args.types) not in (1, len(centres)):
        parser.error(f"--types takes 1 or {len(centres)} values for --layout {args.layout}")
    return centres, np.resize(np.array(args.types), len(centres))


def run_data(args, source):
    parser = args.subparser
    if args.center is not None:
        center = np.array(args.center)
    elif args.box is not None:
        center = 0.5 * (np.array(args.box[0::2]) + np.array(args.box[1::2]))
    else:
        center = np.zeros(2)
    rng = np.random.default_rng(args.seed)
    centres, types = layout(args, parser, center, rng)
    box = args.box if args.box is not None else cells.enclosing_box(centres, args.radius, args.margin, center)
    box_text = " ".join(f"{b:g}" for b in box)
    if args.wrap and args.layout in ("random", "cluster", "band"):
        period = (box[1] - box[0], box[3] - box[2])
        if cells.min_distance(centres, period) < 2.0 * args.radius + args.min_gap - 1e-9:
            parser.error(f"cells overlap their periodic images in box {box_text}: enlarge --box")
    phases = cells.random_phases(len(centres), args.n, rng)
    lammpsio.write_data(output(args.output), centres, types, n=args.n, radius=args.radius, box=box,
                        ntypes=args.ntypes, nbondtypes=args.nbondtypes, cell_mass=args.cell_mass,
                        phases=phases, wrap=args.wrap, source=source, angles=args.angles)
    soft = np.count_nonzero(types == cells.SOFT)
    print(f"epicell-cells: {len(centres)} cells ({soft} of type {cells.SOFT}), {len(centres) * args.n} beads, "
          f"box {box_text}", file=sys.stderr)
    print(lammpsio.data_hint(args.n), file=sys.stderr)


def main(argv=None):
    """The command line: ``argv`` without the program name (default: sys.argv[1:]).
    Returns 0; option errors and bad layouts raise SystemExit with the message."""
    argv = sys.argv[1:] if argv is None else [str(a) for a in argv]
    parser = build_parser()
    args = parser.parse_args(argv)
    source = "epicell-cells " + shlex.join(argv)
    try:
        args.run(args, source)
    except ValueError as error:
        sys.exit(f"epicell-cells {args.command}: {error}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""write_data and read_data of the per-cell state on 4 ranks: every rank agrees on which
fix writes the shared section (a disagreement deadlocked write_data), and the state read
back on 4 ranks equals the state written, bead by bead."""
import numpy as np

from conftest import POTENTIALS, grid_tissue


def state_dump(folder):
    lines = (folder / "state.dump").read_text().splitlines()
    start = max(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    data = np.array([[float(v) for v in l.split()] for l in lines[start + 1:]])
    return data[np.argsort(data[:, 0])]


def test_state_survives_write_data_and_read_data_on_4_ranks(run_lammps, tmp_path):
    data = grid_tissue(tmp_path)
    params = POTENTIALS / "epicell2d.params"
    styles = f"""bond_style epicell/membrane
bond_coeff * file {params} stiff soft
pair_style epicell/contact
pair_coeff * * file {params} stiff soft
"""
    fixes = """fix p all epicell/pressure law tissue type * 10.0 60.0 2.0
fix div all epicell/divide 100 pressure p type * 1000 0 0 0
"""
    dump = """dump d all custom 1 state.dump id mol f_p[1] f_p[2] f_div[1] f_div[2] f_div[3]
dump_modify d format float %.17g
run 0
"""
    written = run_lammps(f"""units micro
dimension 2
atom_style bond
boundary p p p
atom_modify map array
read_data {data}
special_bonds lj 0.0 1.0 1.0
comm_modify cutoff 2.0
{styles}{fixes}fix nve all nve
fix 2d all enforce2d
timestep 0.005
run 200
write_data {tmp_path}/grown.data pair ij
{dump}""", 4, "written")
    box = [l.split()[:2] for l in (tmp_path / "grown.data").read_text().splitlines()
           if l.endswith(("xlo xhi", "ylo yhi", "zlo zhi"))]
    bounds = " ".join(v for b in box for v in b)
    read = run_lammps(f"""units micro
dimension 2
atom_style bond
boundary p p p
atom_modify map array
region box block {bounds}
create_box 2 box bond/types 2 extra/bond/per/atom 2 extra/special/per/atom 6
special_bonds lj 0.0 1.0 1.0
comm_modify cutoff 2.0
{styles}{fixes}read_data {tmp_path}/grown.data add append fix p EpiCellGlobal-p EpiCellState fix div EpiCellGlobal-div NULL
timestep 0.005
{dump}""", 4, "read")
    before, after = state_dump(written), state_dump(read)
    assert before.shape == after.shape
    assert np.array_equal(before, after), np.abs(before - after).max()
    # the tissue pressure after 200 steps: 10 + 2 * 200 * 0.005 = 12 in every cell
    assert np.allclose(after[:, 2], 12.0, atol=1e-12)

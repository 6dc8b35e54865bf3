#include "styles/fix_cell_state.h"

#include "atom.h"
#include "memory.h"

using namespace LAMMPS_NS;

FixEpiCellState::FixEpiCellState(LAMMPS *lmp, int narg, char **arg, int ncols_) :
    Fix(lmp, narg, arg), ncols(ncols_), state(nullptr), registered(false)
{
  peratom_flag = 1;
  size_peratom_cols = ncols;
  peratom_freq = 1;
  create_attribute = 1;
  restart_peratom = 1;
  maxexchange = ncols;
}

void FixEpiCellState::init_state()
{
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  registered = true;
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixEpiCellState::~FixEpiCellState()
{
  if (registered) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(state);
}

double FixEpiCellState::memory_usage()
{
  return (double) atom->nmax * ncols * sizeof(double);
}

void FixEpiCellState::grow_arrays(int nmax)
{
  memory->grow(state, nmax, ncols, "fix_epicell:state");
  array_atom = state;
}

void FixEpiCellState::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < ncols; k++) state[j][k] = state[i][k];
}

int FixEpiCellState::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < ncols; k++) buf[k] = state[i][k];
  return ncols;
}

int FixEpiCellState::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < ncols; k++) state[nlocal][k] = buf[k];
  return ncols;
}

int FixEpiCellState::pack_restart(int i, double *buf)
{
  buf[0] = ncols + 1;
  for (int k = 0; k < ncols; k++) buf[k + 1] = state[i][k];
  return ncols + 1;
}

void FixEpiCellState::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  for (int k = 0; k < ncols; k++) state[nlocal][k] = extra[nlocal][m++];
}

int FixEpiCellState::size_restart(int)
{
  return ncols + 1;
}

int FixEpiCellState::maxsize_restart()
{
  return ncols + 1;
}

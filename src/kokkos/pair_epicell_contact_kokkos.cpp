/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "kokkos/pair_epicell_contact_kokkos.h"

#include "compat/epicell_compat.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "force.h"
#include "kokkos.h"
#include "memory_kokkos.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

namespace {
const char kk_cmd[] = "pair_style epicell/contact/kk";
}

template <class DeviceType>
PairEpiCellContactKokkos<DeviceType>::PairEpiCellContactKokkos(LAMMPS *lmp) :
    PairEpiCellContact(lmp)
{
  if (!lmp->kokkos)
    error->all(FLERR,
               "{}: KOKKOS is not enabled: run lmp with '-k on' (and '-sf kk' to pick the /kk "
               "styles), or use pair_style epicell/contact",
               kk_cmd);
  respa_enable = 0;
  no_virial_fdotr_compute = 1;    // the loop sums the virial (a full list: no ghost forces)
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = X_MASK | V_MASK | F_MASK | TYPE_MASK | MOLECULE_MASK | ENERGY_MASK | VIRIAL_MASK;
  datamask_modify = F_MASK | ENERGY_MASK | VIRIAL_MASK;
}

template <class DeviceType> PairEpiCellContactKokkos<DeviceType>::~PairEpiCellContactKokkos()
{
  if (copymode) return;
  // the arrays whose host side is a DualView's: freed here, not by the base classes
  memoryKK->destroy_kokkos(k_tangent, tangent);
  memoryKK->destroy_kokkos(k_eatom, eatom);
  memoryKK->destroy_kokkos(k_vatom, vatom);
}

template <class DeviceType> void PairEpiCellContactKokkos<DeviceType>::init_style()
{
  PairEpiCellContact::init_style();
  const int n = atom->ntypes;
  k_coeff = Kokkos::DualView<EpiCell::ContactCoeff **, Kokkos::LayoutRight, DeviceType>(
      "pair:coeff", n + 1, n + 1);
  // a half list with one host thread (`package kokkos neigh half`), else a full one: every
  // pair on both sides, no atomics (neigh half/thread and the GPU back ends)
  neighflag = lmp->kokkos->neighflag == HALF ? HALF : FULL;
  const bool host = std::is_same<DeviceType, LMPHostType>::value &&
      !std::is_same<DeviceType, LMPDeviceType>::value;
  const bool device = std::is_same<DeviceType, LMPDeviceType>::value;
#if EPICELL_HAVE_NEIGH_ADD_REQUEST
  auto *request = neighbor->find_request(this);
  request->set_kokkos_host(host);
  request->set_kokkos_device(device);
  if (neighflag == FULL) request->enable_full();
#else
  NeighRequest *request = neighbor->requests[neighbor->nrequest - 1];
  request->kokkos_host = host;
  request->kokkos_device = device;
  request->full = neighflag == FULL;
  request->half = neighflag == HALF;
#endif
}

template <class DeviceType> double PairEpiCellContactKokkos<DeviceType>::init_one(int i, int j)
{
  const double cutone = PairEpiCellContact::init_one(i, j);
  k_coeff.h_view(i, j) = k_coeff.h_view(j, i) = pair_coeffs(i, j);
  k_coeff.template modify<LMPHostType>();
  return cutone;
}

template <class DeviceType> void PairEpiCellContactKokkos<DeviceType>::grow_tangents()
{
  nmax_tangent = atom->nmax;
  memoryKK->destroy_kokkos(k_tangent, tangent);
  memoryKK->create_kokkos(k_tangent, tangent, nmax_tangent, 2, "pair:tangent");
}

template <class DeviceType> void PairEpiCellContactKokkos<DeviceType>::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag, 0);
  if (eflag_atom) {
    memoryKK->destroy_kokkos(k_eatom, eatom);
    memoryKK->create_kokkos(k_eatom, eatom, maxeatom, "pair:eatom");
  }
  if (vflag_atom) {
    memoryKK->destroy_kokkos(k_vatom, vatom);
    memoryKK->create_kokkos(k_vatom, vatom, maxvatom, "pair:vatom");
  }

  // the tangents from the ring topology, and whether this step is tallied: on the host
  if (any_friction)
    atomKK->sync(Host, X_MASK | TAG_MASK | TYPE_MASK | MOLECULE_MASK | SPECIAL_MASK);
  const bool tally = prepare_step();
  if (any_friction) {
    k_tangent.template modify<LMPHostType>();
    k_tangent.template sync<DeviceType>();
  }

  atomKK->sync(execution_space, datamask_read);
  k_coeff.template sync<DeviceType>();
  if (eflag || vflag)
    atomKK->modified(execution_space, datamask_modify);
  else
    atomKK->modified(execution_space, F_MASK);

  EV_FLOAT ev;
  if (evflag)
    ev = any_friction ? run_loop_list<1, 1>() : run_loop_list<1, 0>();
  else
    ev = any_friction ? run_loop_list<0, 1>() : run_loop_list<0, 0>();

  if (eflag_global) eng_vdwl += ev.evdwl;
  if (vflag_global)
    for (int k = 0; k < 6; k++) virial[k] += ev.v[k];
  if (eflag_atom) {
    k_eatom.template modify<DeviceType>();
    k_eatom.template sync<LMPHostType>();
  }
  if (vflag_atom) {
    k_vatom.template modify<DeviceType>();
    k_vatom.template sync<LMPHostType>();
  }
  if (tally) tally_on_host();
}

template <class DeviceType>
template <int EVFLAG, int FRICTION>
EV_FLOAT PairEpiCellContactKokkos<DeviceType>::run_loop_list()
{
  return neighflag == HALF ? run_loop<EVFLAG, FRICTION, 1>() : run_loop<EVFLAG, FRICTION, 0>();
}

template <class DeviceType>
template <int EVFLAG, int FRICTION, int HALF>
EV_FLOAT PairEpiCellContactKokkos<DeviceType>::run_loop()
{
  auto *klist = static_cast<NeighListKokkos<DeviceType> *>(list);
  EpiCellContactFunctorKK<DeviceType, EVFLAG, FRICTION, HALF> loop;
  loop.x = atomKK->k_x.template view<DeviceType>();
  loop.v = atomKK->k_v.template view<DeviceType>();
  loop.f = atomKK->k_f.template view<DeviceType>();
  loop.type = atomKK->k_type.template view<DeviceType>();
  loop.molecule = atomKK->k_molecule.template view<DeviceType>();
  if (FRICTION) loop.tangent = k_tangent.template view<DeviceType>();
  loop.coeff = k_coeff.template view<DeviceType>();
  loop.neighbors = klist->d_neighbors;
  loop.ilist = klist->d_ilist;
  loop.numneigh = klist->d_numneigh;
  if (eflag_atom) loop.eatom = k_eatom.template view<DeviceType>();
  if (vflag_atom) loop.vatom = k_vatom.template view<DeviceType>();
  loop.self_repulsion = self_repulsion;
  loop.nlocal = atom->nlocal;
  loop.newton_pair = force->newton_pair;
  loop.eflag_global = eflag_global;
  loop.eflag_atom = eflag_atom;
  loop.vflag_global = vflag_global;
  loop.vflag_atom = vflag_atom;

  EV_FLOAT ev;
  const Kokkos::RangePolicy<DeviceType> range(0, klist->inum);
  if (EVFLAG)
    Kokkos::parallel_reduce(range, loop, ev);
  else
    Kokkos::parallel_for(range, loop);
  return ev;
}

// The contact tally of this step's forces, on the host: the device loop's bead pairs
// evaluated again by the same pair(), each bead pair once over all ranks (a full list
// holds it on both sides, and across ranks on both owners: counted where the bead with
// the lower ID is owned; a half list as the plain style counts), as the force on the
// lower-ID cell (the plain style's convention).
template <class DeviceType> void PairEpiCellContactKokkos<DeviceType>::tally_on_host()
{
  if (neighflag == HALF) {
    if (any_friction)
      tally_loop<1, 1>();
    else
      tally_loop<0, 1>();
  } else {
    if (any_friction)
      tally_loop<1, 0>();
    else
      tally_loop<0, 0>();
  }
}

template <class DeviceType>
template <int FRICTION, int HALF>
void PairEpiCellContactKokkos<DeviceType>::tally_loop()
{
  auto *klist = static_cast<NeighListKokkos<DeviceType> *>(list);
  atomKK->sync(Host, X_MASK | V_MASK | TYPE_MASK | TAG_MASK | MOLECULE_MASK);
  k_coeff.template sync<LMPHostType>();
  auto neighbors = Kokkos::create_mirror_view(klist->d_neighbors);
  auto ilist = Kokkos::create_mirror_view(klist->d_ilist);
  auto numneigh = Kokkos::create_mirror_view(klist->d_numneigh);
  Kokkos::deep_copy(neighbors, klist->d_neighbors);
  Kokkos::deep_copy(ilist, klist->d_ilist);
  Kokkos::deep_copy(numneigh, klist->d_numneigh);

  EpiCellContactFunctorKK<LMPHostType, 0, FRICTION, HALF> pairs;
  pairs.x = atomKK->k_x.h_view;
  pairs.v = atomKK->k_v.h_view;
  pairs.type = atomKK->k_type.h_view;
  pairs.molecule = atomKK->k_molecule.h_view;
  if (FRICTION) pairs.tangent = k_tangent.h_view;
  pairs.coeff = k_coeff.h_view;
  pairs.self_repulsion = self_repulsion;

  const tagint *tag = atom->tag;
  const tagint *molecule = atom->molecule;
  const int nlocal = atom->nlocal, newton_pair = force->newton_pair;
  std::uint64_t last_key = ~std::uint64_t(0);
  size_t last = 0;
  for (int ii = 0; ii < klist->inum; ii++) {
    const int i = ilist(ii);
    for (int jj = 0; jj < numneigh(i); jj++) {
      const int j = neighbors(i, jj) & NEIGHMASK;
      // each bead pair once over all ranks: on a full list where the lower bead ID is
      // owned; on a half list as the plain style counts it
      if (HALF ? !(j < nlocal || newton_pair || tag[i] < tag[j]) : tag[i] > tag[j]) continue;
      double fx, fy, ffx, ffy, energy, delx, dely;
      bool same_cell;
      if (!pairs.pair(i, j, fx, fy, ffx, ffy, energy, delx, dely, same_cell) || same_cell) continue;
      tally_add(contacts, molecule[i], molecule[j], fx, fy, ffx, ffy, last_key, last);
    }
  }
}

namespace LAMMPS_NS {
template class PairEpiCellContactKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class PairEpiCellContactKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS

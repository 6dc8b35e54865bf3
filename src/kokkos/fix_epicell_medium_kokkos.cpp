/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "kokkos/fix_epicell_medium_kokkos.h"

#include "atom_kokkos.h"
#include "atom_masks.h"
#include "error.h"
#include "lammps.h"

using namespace LAMMPS_NS;

template <class DeviceType>
FixEpiCellMediumKokkos<DeviceType>::FixEpiCellMediumKokkos(LAMMPS *lmp, int narg, char **arg) :
    FixEpiCellMedium(lmp, narg, arg)
{
  if (!lmp->kokkos)
    error->all(FLERR,
               "fix epicell/medium/kk: KOKKOS is not enabled: run lmp with '-k on' (and '-sf "
               "kk' to pick the /kk styles), or use fix epicell/medium");
  kokkosable = 1;
  atomKK = (AtomKokkos *) atom;
  execution_space = ExecutionSpaceFromDevice<DeviceType>::space;
  datamask_read = V_MASK | F_MASK | MASK_MASK | TYPE_MASK;
  datamask_modify = F_MASK;
}

// the plain style's checks and drag coefficients, copied to the execution space
template <class DeviceType> void FixEpiCellMediumKokkos<DeviceType>::init()
{
  FixEpiCellMedium::init();
  const int n = atom->ntypes;
  k_gamma = Kokkos::DualView<double *, DeviceType>("epicell/medium:gamma", n + 1);
  for (int t = 0; t <= n; t++) k_gamma.h_view(t) = t >= 1 ? drag(t) : 0.0;
  k_gamma.template modify<LMPHostType>();
  k_gamma.template sync<DeviceType>();
}

template <class DeviceType> void FixEpiCellMediumKokkos<DeviceType>::post_force(int)
{
  atomKK->sync(execution_space, datamask_read);
  EpiCellMediumFunctorKK<DeviceType> drag_loop;
  drag_loop.v = atomKK->k_v.template view<DeviceType>();
  drag_loop.f = atomKK->k_f.template view<DeviceType>();
  drag_loop.type = atomKK->k_type.template view<DeviceType>();
  drag_loop.mask = atomKK->k_mask.template view<DeviceType>();
  drag_loop.gamma = k_gamma.template view<DeviceType>();
  drag_loop.groupbit = groupbit;
  Kokkos::parallel_for(Kokkos::RangePolicy<DeviceType>(0, atom->nlocal), drag_loop);
  atomKK->modified(execution_space, datamask_modify);
}

namespace LAMMPS_NS {
template class FixEpiCellMediumKokkos<LMPDeviceType>;
#ifdef LMP_KOKKOS_GPU
template class FixEpiCellMediumKokkos<LMPHostType>;
#endif
}    // namespace LAMMPS_NS

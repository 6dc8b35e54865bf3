/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* fix epicell/medium/kk: the KOKKOS variant of fix epicell/medium (run LAMMPS with `-k on`
   and `-sf kk`, or name the style). The same drag F = -gamma_m v per bead, per atom type,
   applied in the KOKKOS execution space: each bead writes only its own force. The same
   arguments; the drag coefficients come from the plain style (styles/fix_epicell_medium). */
#ifdef FIX_CLASS
// clang-format off
// registered by the plugin (plugin/epicell2d_plugin.cpp): epicell/medium/kk, /kk/device, /kk/host
// clang-format on
#else

#ifndef EPICELL_FIX_MEDIUM_KOKKOS_H
#define EPICELL_FIX_MEDIUM_KOKKOS_H

#include "kokkos_type.h"

#include "styles/fix_epicell_medium.h"

namespace LAMMPS_NS {

// f_i -= gamma[type_i] v_i for the beads of the group.
template <class DeviceType> struct EpiCellMediumFunctorKK {
  typedef DeviceType device_type;
  typename ArrayTypes<DeviceType>::t_v_array_randomread v;
  typename ArrayTypes<DeviceType>::t_f_array f;
  typename ArrayTypes<DeviceType>::t_int_1d_randomread type, mask;
  Kokkos::View<double *, DeviceType> gamma;
  int groupbit = 0;

  KOKKOS_INLINE_FUNCTION
  void operator()(const int i) const
  {
    if (!(mask(i) & groupbit)) return;
    const double drag = gamma(type(i));
    f(i, 0) -= drag * v(i, 0);
    f(i, 1) -= drag * v(i, 1);
    f(i, 2) -= drag * v(i, 2);
  }
};

template <class DeviceType> class FixEpiCellMediumKokkos : public FixEpiCellMedium {
 public:
  FixEpiCellMediumKokkos(class LAMMPS *, int, char **);
  void init() override;
  void post_force(int) override;

 private:
  Kokkos::DualView<double *, DeviceType> k_gamma;
};

}    // namespace LAMMPS_NS

#endif
#endif

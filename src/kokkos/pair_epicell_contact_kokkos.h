/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* pair_style epicell/contact/kk: the KOKKOS variant of epicell/contact (run LAMMPS with
   `-k on` and `-sf kk`, or name the style). Same force law (styles/contact_law.h), same
   keywords, coefficients and outputs as the plain style (styles/pair_epicell_contact.h).

   What runs where (doc/kokkos.md):
   - the force loop (repulsion, adhesion, friction, energy and virial) runs in the KOKKOS
     execution space over a full neighbour list: each owned bead sums the forces of all its
     neighbours and writes only its own force, so no atomics are needed on any back end;
     pair energy and virial take half of each pair from either side. With one host thread
     (`package kokkos neigh half`, LAMMPS's default there) it runs over a half list instead,
     writing both beads' forces, as the plain style does (half the pair work);
   - the membrane tangents that friction needs come from the ring topology on the host
     (as the plain style computes them, forward-communicated to ghosts), then are copied
     into a device view: a per-step transfer of 2 doubles per bead on a GPU, none on the
     host back ends;
   - the cell-pair contact tally (compute epicell/contact, death by contact pressure) runs
     on the host on the steps it is read: the forces of those steps come from the device
     loop, the tally sums the same bead-pair forces again, each bead pair once over all
     ranks (on a full list counted where the bead with the lower ID sits). */
#ifdef PAIR_CLASS
// clang-format off
// registered by the plugin (plugin/epicell2d_plugin.cpp): epicell/contact/kk, /kk/device, /kk/host
// clang-format on
#else

#ifndef EPICELL_PAIR_CONTACT_KOKKOS_H
#define EPICELL_PAIR_CONTACT_KOKKOS_H

#include "kokkos_type.h"    // before contact_law.h: its functions become KOKKOS_INLINE_FUNCTIONs

#include "styles/pair_epicell_contact.h"

#include "neigh_list_kokkos.h"

namespace LAMMPS_NS {

// The device loop over the neighbour list (HALF: a half list, run by one thread; else a
// full one): forces into f, energy and virial into the reduction (EVFLAG) and per-atom
// arrays. pair() is the one bead-pair evaluation that the host tally also calls, on host
// copies of the same views.
template <class DeviceType, int EVFLAG, int FRICTION, int HALF> struct EpiCellContactFunctorKK {
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;
  typedef EV_FLOAT value_type;

  typename AT::t_x_array_randomread x;
  typename AT::t_v_array_randomread v;
  typename AT::t_f_array f;
  typename AT::t_int_1d_randomread type;
  typename AT::t_tagint_1d_randomread molecule;
  typename AT::t_ffloat_2d tangent;
  Kokkos::View<EpiCell::ContactCoeff **, Kokkos::LayoutRight, DeviceType> coeff;
  typename AT::t_neighbors_2d neighbors;
  typename AT::t_int_1d ilist, numneigh;
  typename AT::t_efloat_1d eatom;
  typename AT::t_virial_array vatom;
  int self_repulsion = 0;
  int nlocal = 0, newton_pair = 1;
  int eflag_global = 0, vflag_global = 0, eflag_atom = 0, vflag_atom = 0;

  // The force on i from j (conservative f, friction ff) and the pair energy; false when
  // the pair does not interact. same_cell: both beads belong to one cell.
  KOKKOS_INLINE_FUNCTION
  bool pair(int i, int j, double &fx, double &fy, double &ffx, double &ffy, double &energy,
            double &delx, double &dely, bool &same_cell) const
  {
    const int itype = type(i), jtype = type(j);
    const EpiCell::ContactCoeff &c = coeff(itype, jtype);
    delx = x(i, 0) - x(j, 0);
    dely = x(i, 1) - x(j, 1);
    const double rsq = delx * delx + dely * dely;
    if (rsq >= c.cutsq) return false;
    same_cell = molecule(i) == molecule(j);
    if (same_cell && (!self_repulsion || rsq >= c.rR * c.rR)) return false;
    const double r = sqrt(rsq);
    energy = 0.0;
    const double fpair = same_cell ? EpiCell::self_force_law(c, r, energy)
                                   : EpiCell::contact_force_law(c, r, energy);
    const double fr = r > 0.0 ? fpair / r : 0.0;
    fx = fr * delx;
    fy = fr * dely;
    ffx = ffy = 0.0;
    if (FRICTION && !same_cell && c.mu > 0.0 && r < c.rA)
      EpiCell::friction_law(tangent(i, 0), tangent(i, 1), tangent(j, 0), tangent(j, 1),
                            v(i, 0) - v(j, 0), v(i, 1) - v(j, 1), c.mu, ffx, ffy);
    return true;
  }

  KOKKOS_INLINE_FUNCTION
  void operator()(const int ii, EV_FLOAT &ev) const
  {
    const int i = ilist(ii);
    const int jnum = numneigh(i);
    double fxi = 0.0, fyi = 0.0;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = neighbors(i, jj) & NEIGHMASK;
      double fx, fy, ffx, ffy, energy, delx, dely;
      bool same_cell;
      if (!pair(i, j, fx, fy, ffx, ffy, energy, delx, dely, same_cell)) continue;
      const double tx = fx + ffx, ty = fy + ffy;
      fxi += tx;
      fyi += ty;
      // a half list holds each pair once (j's share written here: one thread only, the
      // kokkos package's `neigh half`), a full list on both sides (half from each)
      const bool j_here = HALF && (newton_pair || j < nlocal);
      if (j_here) {
        f(j, 0) -= tx;
        f(j, 1) -= ty;
      }
      if (EVFLAG) {
        // Pair::ev_tally's shares: the whole pair when j's share is counted here too
        const double share = j_here ? 1.0 : 0.5;
        if (eflag_global) ev.evdwl += share * energy;
        const double v0 = delx * tx, v1 = dely * ty, v3 = delx * ty;
        if (vflag_global) {
          ev.v[0] += share * v0;
          ev.v[1] += share * v1;
          ev.v[3] += share * v3;
        }
        if (eflag_atom) {
          eatom(i) += 0.5 * energy;
          if (j_here) eatom(j) += 0.5 * energy;
        }
        if (vflag_atom) {
          vatom(i, 0) += 0.5 * v0;
          vatom(i, 1) += 0.5 * v1;
          vatom(i, 3) += 0.5 * v3;
          if (j_here) {
            vatom(j, 0) += 0.5 * v0;
            vatom(j, 1) += 0.5 * v1;
            vatom(j, 3) += 0.5 * v3;
          }
        }
      }
    }
    f(i, 0) += fxi;
    f(i, 1) += fyi;
  }

  KOKKOS_INLINE_FUNCTION
  void operator()(const int ii) const
  {
    EV_FLOAT ev;
    this->operator()(ii, ev);
  }
};

template <class DeviceType> class PairEpiCellContactKokkos : public PairEpiCellContact {
 public:
  typedef DeviceType device_type;
  typedef ArrayTypes<DeviceType> AT;

  PairEpiCellContactKokkos(class LAMMPS *);
  ~PairEpiCellContactKokkos() override;
  void compute(int, int) override;
  void init_style() override;
  double init_one(int, int) override;

 protected:
  Kokkos::DualView<EpiCell::ContactCoeff **, Kokkos::LayoutRight, DeviceType> k_coeff;
  DAT::tdual_ffloat_2d k_tangent;
  DAT::tdual_efloat_1d k_eatom;
  DAT::tdual_virial_array k_vatom;

  void grow_tangents() override;
  // the kokkos package's neighbour setting: HALF (one thread, a half list) or else a full one
  int neighflag = 0;
  template <int EVFLAG, int FRICTION, int HALF> EV_FLOAT run_loop();
  template <int EVFLAG, int FRICTION> EV_FLOAT run_loop_list();
  void tally_on_host();
  template <int FRICTION, int HALF> void tally_loop();
};

}    // namespace LAMMPS_NS

#endif
#endif

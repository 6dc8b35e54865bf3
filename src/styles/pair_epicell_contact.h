/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* EpiCell2D cell-cell contact between beads of different cells:
     repulsion   r < rR:        U = (kR/2)(rR - r)^2
     adhesion    rR <= r < rA:  attractive tent force, zero at rR and rA, peak kA (rA - rR)/2
                                at the midpoint; U continuous, U(rA) = 0
     friction    r < rA:        F_i = -mu (v_ij . t) t, F_j = -F_i, with t the shared unit
                                tangent of the two membranes at the contact
   Same-cell pairs that LAMMPS's special_bonds leave in the neighbour list get repulsion
   only, when `self yes` (to stop crumpled or dead rings from crossing themselves). */
#ifdef PAIR_CLASS
// clang-format off
PairStyle(epicell/contact,PairEpiCellContact);
// clang-format on
#else

#ifndef EPICELL_PAIR_CONTACT_H
#define EPICELL_PAIR_CONTACT_H

#include "cells/cell_contacts.h"
#include "cells/contact_tally.h"
#include "styles/contact_law.h"

#include "pair.h"

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace EpiCell {
class ParamFile;
class RingTopology;
}    // namespace EpiCell

namespace LAMMPS_NS {

class PairEpiCellContact : public Pair, public EpiCell::ContactTallySource {
 public:
  // Per cell pair, keyed by contact_key(a, b): the forces on the lower-ID cell from the
  // other, summed over their bead contacts (cells/contact_tally.h).
  using ContactSum = EpiCell::ContactSum;
  using ContactMap = EpiCell::ContactTally;

  PairEpiCellContact(class LAMMPS *);
  ~PairEpiCellContact() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // Styles that report cell-cell contact forces switch the tally on, each with the steps
  // whose force evaluation it reads (`when`): a compute the steps its outputs scheduled
  // (Compute::matchstep, as LAMMPS does for energy tallies), fix epicell/divide the step
  // before each check. The map holds this rank's share of the last tallied evaluation,
  // each bead pair counted once. Keyed by the requesting style and idempotent (as
  // Pair::add_tally_callback): a style registers in every init() and deregisters from
  // whatever pair is current in its destructor, so it never calls into a pair that a
  // later pair_style command deleted.
  using TallyWhen = std::function<bool(bigint)>;
  void add_contact_tally(const void *requester, TallyWhen when)
  {
    tally_requesters[requester] = std::move(when);
  }
  void remove_contact_tally(const void *requester) { tally_requesters.erase(requester); }
  // The tally of the force evaluation at `step`; an error that names `who` and the remedy
  // if that evaluation was not tallied (nobody had asked for that step).
  const ContactMap &contact_tally(bigint step, const char *who) const override;
  // The pair style epicell/contact in use (or its /omp, /kk variant, alone or in pair
  // hybrid), or nullptr.
  static PairEpiCellContact *find(LAMMPS *lmp);
  // Two cell IDs in 64 bits, the lower in the high half: exact for IDs up to
  // kMaxKeyCell. With 32-bit tags (smallbig, smallsmall) every ID fits; under bigbig the
  // pair's setup and fix epicell/divide stop before a cell ID beyond it exists.
  static std::uint64_t contact_key(tagint a, tagint b);
  static constexpr std::int64_t kMaxKeyCell = 0xffffffffLL;
  // Collective. Stops the run when a cell ID above kMaxKeyCell exists or is about to.
  static void require_key_cells(LAMMPS *lmp, std::int64_t largest, const char *who);
  // Adds one bead pair's force on bead i (conservative f, friction ff) of cell moli from
  // cell molj to the tally, as the force on the lower-ID cell. last_key / last cache the
  // previous cell pair's entry: a bead's contacts with one neighbour cell come in runs.
  static void tally_add(ContactMap &tally, tagint moli, tagint molj, double fx, double fy,
                        double ffx, double ffy, std::uint64_t &last_key, size_t &last)
  {
    const double s = moli < molj ? 1.0 : -1.0;
    const std::uint64_t key = contact_key(moli, molj);
    if (key != last_key) {
      last = tally.index(key);    // an index survives the table's growth
      last_key = key;
    }
    ContactSum &c = tally.at(last);
    c.fc[0] += s * fx;
    c.fc[1] += s * fy;
    c.ff[0] += s * ffx;
    c.ff[1] += s * ffy;
    c.contacts++;
  }

  // Conservative force along r (positive pushes apart) and energy, for one type pair.
  // (After init: the coefficients of every type pair are set in init_one.)
  double contact_force(int itype, int jtype, double r, double &energy) const
  {
    return EpiCell::contact_force_law(pair_coeffs(itype, jtype), r, energy);
  }
  const EpiCell::ContactCoeff &pair_coeffs(int itype, int jtype) const
  {
    return coeffs[(size_t) itype * coeff_stride + jtype];
  }

 protected:
  void warn_friction_time_step();
  double **kR, **rR, **kA, **rA, **mu;
  double **cut;
  // adhesion well depth kA (rA - rR)^2 / 4 (U continuous at rR, zero from rA on) and the
  // tent's midpoint (rR + rA) / 2, set in init_one
  double **well, **rmid;
  // every type pair's coefficients as the loops read them, row itype of coeff_stride
  // (ntypes + 1) entries, filled in init_one
  std::vector<EpiCell::ContactCoeff> coeffs;
  int coeff_stride = 0;
  int self_repulsion;
  bool any_friction;
  std::map<const void *, TallyWhen> tally_requesters;
  ContactMap contacts;
  bigint tallied_at;

  int nmax_tangent;
  double **tangent;
  EpiCell::RingTopology *ring;

  void allocate();
  void set_pair(int i, int j, double kr, double rr, double ka, double ra, double mu_one);
  void set_masses_from_file(const EpiCell::ParamFile &params,
                            const std::vector<std::string> &names);
  void compute_tangents();
  // (re)allocates `tangent` for atom->nmax beads (the KOKKOS variant: in a DualView)
  virtual void grow_tangents();
  bool prepare_step();
  // At a run's setup: warns when membranes of two cells cross (cells placed overlapping),
  // naming a pair of them. Collective.
  void warn_crossed_membranes();
  void eval(int from, int to, double **f, ContactMap *tally, void *ctx);
  // the loop of eval, its per-pair branches on energy/virial, tally and friction resolved
  // at compile time (LAMMPS's EVFLAG templates)
  template <bool EVFLAG, bool TALLY, bool FRICTION>
  void eval_loop(int from, int to, double **f, ContactMap *tally, void *ctx);
  // energy and virial of one bead pair (Pair::ev_tally_xyz; the /omp style: per thread)
  virtual void tally_pair(int i, int j, int nlocal, int newton_pair, double energy, double fx,
                          double fy, double delx, double dely, void *ctx);
};

}    // namespace LAMMPS_NS

#endif
#endif

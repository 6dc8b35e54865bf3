/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// One place for the LAMMPS API differences between the versions we build against
// (29 Sep 2021 = Debian 12, 4 Feb 2025 = Debian 13).
//
// EPICELL_LAMMPS_VERSION (YYYYMMDD of the host's LAMMPS_VERSION string in version.h) is
// set by CMake. CMake also reads the host's headers for the features below and defines
// EPICELL_HAVE_<FEATURE> to 0 or 1; when a build system does not, the release date of
// the feature decides. Member functions are detected at compile time (SFINAE), so that
// their branch never depends on a date.
#ifndef EPICELL_COMPAT_H
#define EPICELL_COMPAT_H

#include "bond.h"
#include "comm.h"
#include "compute.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair.h"

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#ifndef EPICELL_LAMMPS_VERSION
#error "EPICELL_LAMMPS_VERSION must be defined by the build system"
#endif

// Feature release 24 Mar 2022 replaced Comm::forward_comm_pair/_fix/_compute/_dump and
// their reverse_comm_* twins by overloads forward_comm(Pair *) ... (lammps PR #3148,
// opened 22 Feb 2022 after the 17 Feb 2022 release; doc/src/Developer_updating.rst of
// 4 Feb 2025: "versionchanged:: 24Mar2022"). 29 Sep 2021 has only the old names,
// 4 Feb 2025 only the new ones.
#ifndef EPICELL_HAVE_COMM_OVERLOADS
#if EPICELL_LAMMPS_VERSION >= 20220324
#define EPICELL_HAVE_COMM_OVERLOADS 1
#else
#define EPICELL_HAVE_COMM_OVERLOADS 0
#endif
#endif

// Feature release 24 Mar 2022 also replaced Neighbor::request() + writing the public
// NeighRequest members (pair, fix, compute, half, full, occasional, ...) by
// Neighbor::add_request(style, NeighConst::REQ_* flags); 4 Feb 2025 makes the members
// protected (doc/src/Developer_updating.rst: "versionchanged:: 24Mar2022").
#ifndef EPICELL_HAVE_NEIGH_ADD_REQUEST
#if EPICELL_LAMMPS_VERSION >= 20220324
#define EPICELL_HAVE_NEIGH_ADD_REQUEST 1
#else
#define EPICELL_HAVE_NEIGH_ADD_REQUEST 0
#endif
#endif

namespace EpiCell {

namespace detail {
  template <class M, class = void> struct has_get_fix_by_id : std::false_type {
  };
  template <class M>
  struct has_get_fix_by_id<
      M, std::void_t<decltype(std::declval<M &>().get_fix_by_id(std::string()))>> : std::true_type {
  };

  template <class M, class = void> struct has_get_fix_by_index : std::false_type {
  };
  template <class M>
  struct has_get_fix_by_index<M, std::void_t<decltype(std::declval<M &>().get_fix_by_index(0))>> :
      std::true_type {
  };

  template <class M, class = void> struct has_get_compute_by_id : std::false_type {
  };
  template <class M>
  struct has_get_compute_by_id<
      M, std::void_t<decltype(std::declval<M &>().get_compute_by_id(std::string()))>> :
      std::true_type {
  };

  template <class B, class = void> struct has_single_extra : std::false_type {
  };
  template <class B>
  struct has_single_extra<B,
                          std::void_t<decltype(std::declval<B &>().single_extra),
                                      decltype(std::declval<B &>().svector)>> : std::true_type {
  };
}    // namespace detail

// ---- communication ---------------------------------------------------------------

// Forward communication of a Pair, always of the pair's comm_forward values (29 Sep 2021
// has no size argument for pairs).
inline void forward_comm_pair(LAMMPS_NS::Comm *comm, LAMMPS_NS::Pair *pair)
{
#if EPICELL_HAVE_COMM_OVERLOADS
  comm->forward_comm(pair);
#else
  comm->forward_comm_pair(pair);
#endif
}

// Reverse communication of a Compute's comm_reverse values from ghosts to their owners.
inline void reverse_comm_compute(LAMMPS_NS::Comm *comm, LAMMPS_NS::Compute *compute)
{
#if EPICELL_HAVE_COMM_OVERLOADS
  comm->reverse_comm(compute);
#else
  comm->reverse_comm_compute(compute);
#endif
}

// ---- neighbor list requests -------------------------------------------------------

// Flags for request_neighbor_list(), combined with |: the NeighConst::REQ_* values.
#if EPICELL_HAVE_NEIGH_ADD_REQUEST
enum NeighFlags : int {
  REQ_DEFAULT = LAMMPS_NS::NeighConst::REQ_DEFAULT,    // half list, built every reneighboring
  REQ_FULL = LAMMPS_NS::NeighConst::REQ_FULL,
  REQ_OCCASIONAL = LAMMPS_NS::NeighConst::REQ_OCCASIONAL    // built by neighbor->build_one()
};
#else
enum NeighFlags : int { REQ_DEFAULT = 0, REQ_FULL = 1 << 0, REQ_OCCASIONAL = 1 << 4 };
#endif

// Requests a neighbor list for a Pair, Fix or Compute (call in its init() / init_style();
// the list arrives in init_list()). `instance` is the style's instance_me (used by the
// old API only).
template <class Style>
inline void request_neighbor_list(LAMMPS_NS::Neighbor *neighbor, Style *style, int instance,
                                  int flags = REQ_DEFAULT)
{
#if EPICELL_HAVE_NEIGH_ADD_REQUEST
  (void) instance;
  neighbor->add_request(style, flags);
#else
  const int irequest = neighbor->request(style, instance);
  LAMMPS_NS::NeighRequest *req = neighbor->requests[irequest];
  if constexpr (std::is_base_of_v<LAMMPS_NS::Pair, Style>) {
    // pair = 1 is the default
  } else if constexpr (std::is_base_of_v<LAMMPS_NS::Fix, Style>) {
    req->pair = 0;
    req->fix = 1;
  } else {
    static_assert(std::is_base_of_v<LAMMPS_NS::Compute, Style>,
                  "request_neighbor_list: a Pair, Fix or Compute requests neighbor lists");
    req->pair = 0;
    req->compute = 1;
  }
  if (flags & REQ_FULL) {
    req->half = 0;
    req->full = 1;
  }
  if (flags & REQ_OCCASIONAL) req->occasional = 1;
#endif
}

// ---- fixes and computes by ID ----------------------------------------------------
// Modify::get_fix_by_id()/get_compute_by_id() (lammps PR #3001, after 29 Sep 2021)
// replace find_fix()/find_compute() + fix[]/compute[], which 4 Feb 2025 marks deprecated.

template <class M = LAMMPS_NS::Modify>
inline LAMMPS_NS::Fix *find_fix(M *modify, const std::string &id)
{
  if constexpr (detail::has_get_fix_by_id<M>::value) {
    return modify->get_fix_by_id(id);
  } else {
    const int i = modify->find_fix(id);
    return i < 0 ? nullptr : modify->fix[i];
  }
}

// Every fix, in the order defined: Modify::get_fix_by_index() where it exists (4 Feb
// 2025), else Modify's public fix[] array (29 Sep 2021). Not Modify::get_fix_list(): in
// 4 Feb 2025 it rebuilds the one vector it returns on every call, and write_data iterates
// over that vector while it calls the fixes' data-section functions, which list the fixes
// again (a call there invalidated write_data's loop: a segfault).
template <class M = LAMMPS_NS::Modify> inline std::vector<LAMMPS_NS::Fix *> all_fixes(M *modify)
{
  std::vector<LAMMPS_NS::Fix *> out;
  out.reserve(modify->nfix);
  for (int k = 0; k < modify->nfix; k++) {
    if constexpr (detail::has_get_fix_by_index<M>::value)
      out.push_back(modify->get_fix_by_index(k));
    else
      out.push_back(modify->fix[k]);
  }
  return out;
}

// The fix state a restart file holds, for fixes not yet defined: Modify keeps it in
// protected members (nfix_restart_global/peratom, id_/style_restart_global/peratom; the
// same names in 29 Sep 2021 and 4 Feb 2025). A pointer to a member named through a
// derived class reads them without changing LAMMPS.
struct RestartFixList {
  int n;
  char **ids, **styles;
};
namespace detail {
  struct RestartLists : LAMMPS_NS::Modify {
    static int LAMMPS_NS::Modify::*n_peratom() { return &RestartLists::nfix_restart_peratom; }
    static int LAMMPS_NS::Modify::*n_global() { return &RestartLists::nfix_restart_global; }
    static char **LAMMPS_NS::Modify::*ids_peratom() { return &RestartLists::id_restart_peratom; }
    static char **LAMMPS_NS::Modify::*styles_peratom()
    {
      return &RestartLists::style_restart_peratom;
    }
    static char **LAMMPS_NS::Modify::*ids_global() { return &RestartLists::id_restart_global; }
    static char **LAMMPS_NS::Modify::*styles_global()
    {
      return &RestartLists::style_restart_global;
    }
  };
}    // namespace detail
inline RestartFixList restart_fixes_peratom(LAMMPS_NS::Modify *m)
{
  return {m->*detail::RestartLists::n_peratom(), m->*detail::RestartLists::ids_peratom(),
          m->*detail::RestartLists::styles_peratom()};
}
inline RestartFixList restart_fixes_global(LAMMPS_NS::Modify *m)
{
  return {m->*detail::RestartLists::n_global(), m->*detail::RestartLists::ids_global(),
          m->*detail::RestartLists::styles_global()};
}

// The argument list of 'fix ID group viscous 0.0' built from a fix's own first three
// arguments: fix epicell/medium is a FixViscous whose per-type drags it sets itself.
// FixViscous(lmp, narg, arg) takes 'ID group viscous gamma [scale T ratio ...]' in 29 Sep
// 2021 and 4 Feb 2025 alike. A temporary: it lives until the base constructor returns.
class ViscousArgs {
 public:
  explicit ViscousArgs(char **arg) : args_{arg[0], arg[1], arg[2], zero_} {}
  char **data() { return args_; }

 private:
  char zero_[4] = {'0', '.', '0', '\0'};
  char *args_[4];
};

template <class M = LAMMPS_NS::Modify>
inline LAMMPS_NS::Compute *find_compute(M *modify, const std::string &id)
{
  if constexpr (detail::has_get_compute_by_id<M>::value) {
    return modify->get_compute_by_id(id);
  } else {
    const int i = modify->find_compute(id);
    return i < 0 ? nullptr : modify->compute[i];
  }
}

// ---- extra per-bond values (compute bond/local b1 ... bN) ------------------------
// Since the BPM package (feature release 4 May 2022) Bond has `int single_extra` (number
// of extra values) and `double *svector` (their values, filled by Bond::single() for
// the bond it was called for; Bond allocates nothing and frees nothing: the style owns
// svector). compute bond/local calls single() for every bond and reports svector[N-1]
// as bN; it refuses bN > single_extra at init. 29 Sep 2021 has neither member: there
// these helpers do nothing.

// In the bond style's constructor: export n extra values.
template <class B> inline void bond_extra_init(B *bond, int n)
{
  if constexpr (detail::has_single_extra<B>::value) {
    bond->single_extra = n;
    bond->svector = n > 0 ? new double[n]() : nullptr;
  }
}

// In the bond style's destructor: Bond::~Bond() does not free svector (as BPM styles do,
// free it unconditionally).
template <class B> inline void bond_extra_free(B *bond)
{
  if constexpr (detail::has_single_extra<B>::value) {
    delete[] bond->svector;
    bond->svector = nullptr;
    bond->single_extra = 0;
  }
}

// In the bond style's settings() (bond_style line; also called for a sub-style of
// bond_style hybrid, before BondHybrid sizes its own svector): as a sub-style of
// hybrid, export nothing. BondHybrid::copy_svector() of 4 Feb 2025 (and of every
// release before lammps PR #4809, Dec 2025) loops with the condition
// `this_style->single_extra` instead of `l < ...`, so any Bond::single() call
// (compute bond/local engpot/force/fx/b1, bond_write) on a hybrid with a sub-style
// of single_extra > 0 runs off the end of svector and crashes. With this guard,
// compute bond/local b1 under hybrid is a clean error instead.
template <class B> inline void bond_extra_hybrid_guard(B *bond, LAMMPS_NS::LAMMPS *lmp)
{
  if constexpr (detail::has_single_extra<B>::value) {
    if (lmp->force->bond != bond) bond_extra_free(bond);
  }
}

// In the bond style's single(): value k (0-based; compute bond/local b<k+1>).
template <class B> inline void bond_extra_set(B *bond, int k, double value)
{
  if constexpr (detail::has_single_extra<B>::value) {
    if (bond->svector && k < bond->single_extra) bond->svector[k] = value;
  }
}

// The command the input is executing (e.g. "rerun"), nullptr outside one. Input keeps it in
// a protected member (Input::command, "ptr to current command" in input.h of 29 Sep 2021
// and 4 Feb 2025 alike); a pointer to a member named through a derived class reads it
// without changing LAMMPS. Used only to tell a rerun's setups from a run's.
namespace detail {
  struct InputCommand : LAMMPS_NS::Input {
    static char *LAMMPS_NS::Input::*member() { return &InputCommand::command; }
  };
}    // namespace detail

inline const char *current_command(LAMMPS_NS::LAMMPS *lmp)
{
  return lmp->input ? lmp->input->*detail::InputCommand::member() : nullptr;
}

}    // namespace EpiCell

#endif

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
#include "error.h"
#include "lammps.h"
#include "modify.h"
#include "utils.h"

#include <string>
#include <type_traits>
#include <utility>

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
// old name of the macro above
#define EPICELL_NEW_COMM_API EPICELL_HAVE_COMM_OVERLOADS

// utils::logical() (yes/no, on/off, true/false, 1/0) came with lammps PR #2951, after
// 29 Sep 2021 (which lacks it); feature release 27 Oct 2021 is the first with it.
#ifndef EPICELL_HAVE_UTILS_LOGICAL
#if EPICELL_LAMMPS_VERSION >= 20211027
#define EPICELL_HAVE_UTILS_LOGICAL 1
#else
#define EPICELL_HAVE_UTILS_LOGICAL 0
#endif
#endif

namespace EpiCell {

namespace detail {
  template <class M, class = void> struct has_get_fix_by_id : std::false_type {};
  template <class M>
  struct has_get_fix_by_id<M, std::void_t<decltype(std::declval<M &>().get_fix_by_id(std::string()))>>
      : std::true_type {};

  template <class M, class = void> struct has_get_compute_by_id : std::false_type {};
  template <class M>
  struct has_get_compute_by_id<
      M, std::void_t<decltype(std::declval<M &>().get_compute_by_id(std::string()))>>
      : std::true_type {};

  template <class B, class = void> struct has_single_extra : std::false_type {};
  template <class B>
  struct has_single_extra<
      B, std::void_t<decltype(std::declval<B &>().single_extra), decltype(std::declval<B &>().svector)>>
      : std::true_type {};
}    // namespace detail

// ---- communication ---------------------------------------------------------------

// Forward/reverse communication of a Fix (size 0: the fix's comm_forward/comm_reverse).
template <class Style> inline void forward_comm(LAMMPS_NS::Comm *comm, Style *style, int size = 0)
{
#if EPICELL_HAVE_COMM_OVERLOADS
  comm->forward_comm(static_cast<LAMMPS_NS::Fix *>(style), size);
#else
  comm->forward_comm_fix(style, size);
#endif
}

template <class Style> inline void reverse_comm(LAMMPS_NS::Comm *comm, Style *style, int size = 0)
{
#if EPICELL_HAVE_COMM_OVERLOADS
  comm->reverse_comm(static_cast<LAMMPS_NS::Fix *>(style), size);
#else
  comm->reverse_comm_fix(style, size);
#endif
}

// Forward/reverse communication of a Pair, always of the pair's comm_forward/comm_reverse
// values (29 Sep 2021 has no size argument for pairs).
inline void forward_comm_pair(LAMMPS_NS::Comm *comm, LAMMPS_NS::Pair *pair)
{
#if EPICELL_HAVE_COMM_OVERLOADS
  comm->forward_comm(pair);
#else
  comm->forward_comm_pair(pair);
#endif
}

inline void reverse_comm_pair(LAMMPS_NS::Comm *comm, LAMMPS_NS::Pair *pair)
{
#if EPICELL_HAVE_COMM_OVERLOADS
  comm->reverse_comm(pair);
#else
  comm->reverse_comm_pair(pair);
#endif
}

// ---- fixes and computes by ID ----------------------------------------------------
// Modify::get_fix_by_id()/get_compute_by_id() (lammps PR #3001, after 29 Sep 2021)
// replace find_fix()/find_compute() + fix[]/compute[], which 4 Feb 2025 marks deprecated.

template <class M = LAMMPS_NS::Modify> inline LAMMPS_NS::Fix *find_fix(M *modify, const std::string &id)
{
  if constexpr (detail::has_get_fix_by_id<M>::value) {
    return modify->get_fix_by_id(id);
  } else {
    const int i = modify->find_fix(id);
    return i < 0 ? nullptr : modify->fix[i];
  }
}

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

// ---- keyword values --------------------------------------------------------------

// Boolean keyword value: yes/no, on/off, true/false, 1/0 (as utils::logical()); other
// values are an error (Error::one() if do_abort, else Error::all()). Returns 0 or 1.
inline int logical(const char *file, int line, const std::string &str, bool do_abort,
                   LAMMPS_NS::LAMMPS *lmp)
{
#if EPICELL_HAVE_UTILS_LOGICAL
  return LAMMPS_NS::utils::logical(file, line, str, do_abort, lmp);
#else
  if (str == "yes" || str == "on" || str == "true" || str == "1") return 1;
  if (str == "no" || str == "off" || str == "false" || str == "0") return 0;
  const std::string msg = str.empty()
      ? std::string("Expected boolean parameter instead of NULL or empty string in input script "
                    "or data file")
      : "Expected boolean parameter instead of '" + str + "' in input script or data file";
  if (do_abort)
    lmp->error->one(file, line, msg);
  else
    lmp->error->all(file, line, msg);
  return 0;
#endif
}

// ---- extra per-bond values (compute bond/local b1 ... bN) ------------------------
// Since the BPM package (feature release 4 May 2022) Bond has `int single_extra` (number
// of extra values) and `double *svector` (their values, filled by Bond::single() for
// the bond it was called for; Bond allocates nothing and frees nothing: the style owns
// svector). compute bond/local calls single() for every bond and reports svector[N-1]
// as bN; it refuses bN > single_extra at init. 29 Sep 2021 has neither member: there
// these helpers do nothing and bond_extra_supported is false.

constexpr bool bond_extra_supported = detail::has_single_extra<LAMMPS_NS::Bond>::value;

// In the bond style's constructor: export n extra values.
template <class B> inline void bond_extra_init(B *bond, int n)
{
  if constexpr (detail::has_single_extra<B>::value) {
    bond->single_extra = n;
    bond->svector = n > 0 ? new double[n]() : nullptr;
  }
}

// In the bond style's destructor (also when copymode is set: svector is per instance).
template <class B> inline void bond_extra_free(B *bond)
{
  if constexpr (detail::has_single_extra<B>::value) {
    delete[] bond->svector;
    bond->svector = nullptr;
    bond->single_extra = 0;
  }
}

// In the bond style's single(): value k (0-based; compute bond/local b<k+1>).
template <class B> inline void bond_extra_set(B *bond, int k, double value)
{
  if constexpr (detail::has_single_extra<B>::value) {
    if (bond->svector && k < bond->single_extra) bond->svector[k] = value;
  }
}

}    // namespace EpiCell

#endif

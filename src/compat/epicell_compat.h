// One place for the LAMMPS API differences between the versions we build against.
// EPICELL_LAMMPS_VERSION (YYYYMMDD) is detected by CMake from the host's version.h.
#ifndef EPICELL_COMPAT_H
#define EPICELL_COMPAT_H

#include "comm.h"
#include "modify.h"

#include <string>

#ifndef EPICELL_LAMMPS_VERSION
#error "EPICELL_LAMMPS_VERSION must be defined by the build system"
#endif

// Feature release 24 Mar 2022 merged the forward/reverse_comm_* variants into overloads
// of forward_comm()/reverse_comm() and added Modify::get_fix_by_id().
#if EPICELL_LAMMPS_VERSION >= 20220324
#define EPICELL_NEW_COMM_API 1
#else
#define EPICELL_NEW_COMM_API 0
#endif

namespace EpiCell {

template <class Style> inline void forward_comm(LAMMPS_NS::Comm *comm, Style *style, int size = 0)
{
#if EPICELL_NEW_COMM_API
  comm->forward_comm(style, size);
#else
  comm->forward_comm_fix(style, size);
#endif
}

inline void forward_comm_pair(LAMMPS_NS::Comm *comm, LAMMPS_NS::Pair *pair)
{
#if EPICELL_NEW_COMM_API
  comm->forward_comm(pair);
#else
  comm->forward_comm_pair(pair);
#endif
}

inline LAMMPS_NS::Fix *find_fix(LAMMPS_NS::Modify *modify, const std::string &id)
{
#if EPICELL_NEW_COMM_API
  return modify->get_fix_by_id(id);
#else
  const int i = modify->find_fix(id);
  return i < 0 ? nullptr : modify->fix[i];
#endif
}

}    // namespace EpiCell

#endif

/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

/* EpiCell2D per-cell values, for every cell in the group (groups hold whole cells).

     compute ID group epicell/cell [pressure <fix-ID>] [lineage <fix-ID>]

   pressure: a fix epicell/pressure, for the pressure and alive columns (without it:
             pressure 0, alive 1). lineage: a fix whose per-atom array holds each bead's
             cell mother ID in column 1 and generation in column 2 (fix epicell/divide);
             without it both are 0.

   Columns, the same in both outputs: per atom (array_atom: each bead of a cell in the
   group carries its cell's row, others 0) and local (array_local: one row per cell,
   reported by the rank that owns the cell's first bead, so once whatever the ranks):
      1 id          cell (molecule) ID
      2 type        cell type (its beads' atom type)
      3 alive       1 while the cell grows or has a pressure > 0, else 0
      4 area        shoelace area of the ring
      5 perimeter
      6 pressure
      7 xu          area centroid, unwrapped (continuous across periodic boundaries)
      8 yu
      9 x           the centroid wrapped into the periodic box
     10 y
     11 angle       long axis (area second-moment tensor), radians in (-pi/2, pi/2]
     12 aspect      sqrt(lambda_max / lambda_min) of that tensor
     13 strain      mean membrane strain (r - l0)/l0 over the cell's bonds
     14 contacts    number of cells it touches (a bead pair within the contact cutoff)
     15 ftotal      sum over those cells b of |F_ab|, the conservative contact force
     16 fmean       ftotal / contacts (0 without contacts)
     17 mother      mother cell ID
     18 generation
   Contact columns need pair_style epicell/contact and count every touching cell,
   whether in the group or not. */
#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(epicell/cell,ComputeEpiCellCell);
// clang-format on
#else

#ifndef EPICELL_COMPUTE_CELL_H
#define EPICELL_COMPUTE_CELL_H

#include "compute.h"

#include "cells/cell_sums.h"

#include <array>
#include <string>
#include <unordered_map>

namespace EpiCell {
class RingTopology;
}

namespace LAMMPS_NS {

class ComputeEpiCellCell : public Compute {
 public:
  ComputeEpiCellCell(class LAMMPS *, int, char **);
  ~ComputeEpiCellCell() override;
  void init() override;
  void compute_peratom() override;
  void compute_local() override;
  double memory_usage() override;

  enum {
    ID,
    TYPE,
    ALIVE,
    AREA,
    PERIMETER,
    PRESSURE,
    XU,
    YU,
    X,
    Y,
    ANGLE,
    ASPECT,
    STRAIN,
    CONTACTS,
    FTOTAL,
    FMEAN,
    MOTHER,
    GENERATION,
    NCOLUMNS
  };
  using Row = std::array<double, NCOLUMNS>;

 private:
  std::string pressure_id, lineage_id;
  class FixEpiCellPressure *pressure;
  class Fix *lineage;
  class PairEpiCellContact *pair;
  EpiCell::RingTopology *ring;

  // rows of the cells with a bead on this rank, shared by both outputs of one step
  std::unordered_map<tagint, Row> rows;
  bigint evaluated_at;
  int nmax_atom, nmax_local;

  void evaluate();
};

}    // namespace LAMMPS_NS

#endif
#endif

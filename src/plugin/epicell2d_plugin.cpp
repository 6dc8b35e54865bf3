/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// Plugin entry point: `plugin load epicell2dplugin.so` registers every EpiCell2D style.
#include "lammpsplugin.h"
#include "version.h"

#include "library.h"
#include "lmptype.h"

#include "styles/bond_epicell_membrane.h"
#include "styles/compute_epicell_cell.h"
#include "styles/compute_epicell_contact.h"
#include "styles/compute_epicell_strain.h"
#include "styles/fix_epicell_divide.h"
#include "styles/fix_epicell_medium.h"
#include "styles/fix_epicell_pressure.h"
#include "styles/pair_epicell_contact.h"
#ifdef EPICELL_HAVE_OMP
#include "omp/bond_epicell_membrane_omp.h"
#include "omp/fix_epicell_medium_omp.h"
#include "omp/fix_epicell_pressure_omp.h"
#include "omp/pair_epicell_contact_omp.h"
#endif
#ifdef EPICELL_HAVE_KOKKOS
#include "kokkos/fix_epicell_medium_kokkos.h"
#include "kokkos/pair_epicell_contact_kokkos.h"
#endif

#include <cstdio>

using namespace LAMMPS_NS;

namespace {

template <class Style> void *make_style(void *lmp)
{
  return new Style(static_cast<LAMMPS *>(lmp));
}

template <class Style> void *make_command_style(void *lmp, int narg, char **arg)
{
  return new Style(static_cast<LAMMPS *>(lmp), narg, arg);
}

template <class Style> lammpsplugin_factory1 *factory1()
{
  return reinterpret_cast<lammpsplugin_factory1 *>(&make_style<Style>);
}

template <class Style> lammpsplugin_factory2 *factory2()
{
  return reinterpret_cast<lammpsplugin_factory2 *>(&make_command_style<Style>);
}

// A plugin built for other integer sizes than its host corrupts memory silently:
// refuse to register instead.
bool sizes_match(void *lmp)
{
  return lammps_extract_setting(lmp, "bigint") == (int) sizeof(bigint) &&
      lammps_extract_setting(lmp, "tagint") == (int) sizeof(tagint) &&
      lammps_extract_setting(lmp, "imageint") == (int) sizeof(imageint);
}

}    // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  if (!sizes_match(lmp)) {
    fprintf(stderr,
            "epicell2dplugin: built for other LAMMPS integer sizes (LAMMPS_SIZES) than "
            "this LAMMPS; rebuild the plugin with the host's -D LAMMPS_SIZES=...\n");
    return;
  }
  struct Entry {
    const char *style, *name, *info;
    lammpsplugin_factory1 *v1;    // pair and bond styles: (lmp)
    lammpsplugin_factory2 *v2;    // fixes and computes: (lmp, narg, arg)
  };
  const Entry entries[] = {
      {"bond", "epicell/membrane", "EpiCell2D membrane spring (harmonic, K or membrane modulus)",
       factory1<BondEpiCellMembrane>(), nullptr},
      {"pair", "epicell/contact", "EpiCell2D cell-cell repulsion, adhesion and tangential friction",
       factory1<PairEpiCellContact>(), nullptr},
      {"compute", "epicell/cell",
       "EpiCell2D per-cell values: area, shape, pressure, contacts, lineage", nullptr,
       factory2<ComputeEpiCellCell>()},
      {"compute", "epicell/contact",
       "EpiCell2D cell-cell contact forces, one row per pair of cells in contact", nullptr,
       factory2<ComputeEpiCellContact>()},
      {"compute", "epicell/strain", "EpiCell2D membrane strain per ring bond and per bead", nullptr,
       factory2<ComputeEpiCellStrain>()},
      {"fix", "epicell/pressure", "EpiCell2D internal growth pressure of ring cells", nullptr,
       factory2<FixEpiCellPressure>()},
      {"fix", "epicell/medium",
       "EpiCell2D medium friction on every bead (fix viscous, per cell type)", nullptr,
       factory2<FixEpiCellMedium>()},
      {"fix", "epicell/divide", "EpiCell2D division, death and topology insertion of ring cells",
       nullptr, factory2<FixEpiCellDivide>()},
#ifdef EPICELL_HAVE_OMP
      {"bond", "epicell/membrane/omp", "EpiCell2D membrane spring, OpenMP threads",
       factory1<BondEpiCellMembraneOMP>(), nullptr},
      {"pair", "epicell/contact/omp", "EpiCell2D cell-cell contact, OpenMP threads",
       factory1<PairEpiCellContactOMP>(), nullptr},
      {"fix", "epicell/pressure/omp", "EpiCell2D growth pressure, OpenMP threads", nullptr,
       factory2<FixEpiCellPressureOMP>()},
      {"fix", "epicell/medium/omp", "EpiCell2D medium friction, OpenMP threads", nullptr,
       factory2<FixEpiCellMediumOMP>()},
#endif
#ifdef EPICELL_HAVE_KOKKOS
      // as LAMMPS names its KOKKOS styles: /kk runs in the default execution space,
      // /kk/device and /kk/host in the named one (the same one without a GPU back end)
      {"pair", "epicell/contact/kk", "EpiCell2D cell-cell contact, KOKKOS",
       factory1<PairEpiCellContactKokkos<LMPDeviceType>>(), nullptr},
      {"pair", "epicell/contact/kk/device", "EpiCell2D cell-cell contact, KOKKOS device",
       factory1<PairEpiCellContactKokkos<LMPDeviceType>>(), nullptr},
      {"pair", "epicell/contact/kk/host", "EpiCell2D cell-cell contact, KOKKOS host",
       factory1<PairEpiCellContactKokkos<LMPHostType>>(), nullptr},
      {"fix", "epicell/medium/kk", "EpiCell2D medium friction, KOKKOS", nullptr,
       factory2<FixEpiCellMediumKokkos<LMPDeviceType>>()},
      {"fix", "epicell/medium/kk/device", "EpiCell2D medium friction, KOKKOS device", nullptr,
       factory2<FixEpiCellMediumKokkos<LMPDeviceType>>()},
      {"fix", "epicell/medium/kk/host", "EpiCell2D medium friction, KOKKOS host", nullptr,
       factory2<FixEpiCellMediumKokkos<LMPHostType>>()},
#endif
  };

  auto register_plugin = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  for (const Entry &e : entries) {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.author = "EpiCell2D developers";
    plugin.handle = handle;
    plugin.style = e.style;
    plugin.name = e.name;
    plugin.info = e.info;
    if (e.v1)
      plugin.creator.v1 = e.v1;
    else
      plugin.creator.v2 = e.v2;
    register_plugin(&plugin, lmp);
  }
}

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
#include "styles/fix_epicell_pressure.h"
#include "styles/pair_epicell_contact.h"

#include <cstdio>

using namespace LAMMPS_NS;

namespace {

template <class Style> void *make_style(void *lmp)
{
  return new Style(static_cast<LAMMPS *>(lmp));
}

template <class Style> void *make_fix(void *lmp, int narg, char **arg)
{
  return new Style(static_cast<LAMMPS *>(lmp), narg, arg);
}

// computes take the same (lmp, narg, arg) arguments as fixes
template <class Style> void *make_compute(void *lmp, int narg, char **arg)
{
  return make_fix<Style>(lmp, narg, arg);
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
    fprintf(stderr, "epicell2dplugin: built for other LAMMPS integer sizes (LAMMPS_SIZES) than "
                    "this LAMMPS; rebuild the plugin with the host's -D LAMMPS_SIZES=...\n");
    return;
  }
  auto register_plugin = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.author = "EpiCell2D developers";
  plugin.handle = handle;

  plugin.style = "bond";
  plugin.name = "epicell/membrane";
  plugin.info = "EpiCell2D membrane spring (harmonic, K or membrane modulus)";
  plugin.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(&make_style<BondEpiCellMembrane>);
  register_plugin(&plugin, lmp);

  plugin.style = "pair";
  plugin.name = "epicell/contact";
  plugin.info = "EpiCell2D cell-cell repulsion, adhesion and tangential friction";
  plugin.creator.v1 = reinterpret_cast<lammpsplugin_factory1 *>(&make_style<PairEpiCellContact>);
  register_plugin(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "epicell/cell";
  plugin.info = "EpiCell2D per-cell values: area, shape, pressure, contacts, lineage";
  plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(&make_compute<ComputeEpiCellCell>);
  register_plugin(&plugin, lmp);

  plugin.name = "epicell/contact";
  plugin.info = "EpiCell2D cell-cell contact forces, one row per pair of cells in contact";
  plugin.creator.v2 =
      reinterpret_cast<lammpsplugin_factory2 *>(&make_compute<ComputeEpiCellContact>);
  register_plugin(&plugin, lmp);

  plugin.name = "epicell/strain";
  plugin.info = "EpiCell2D membrane strain per ring bond and per bead";
  plugin.creator.v2 =
      reinterpret_cast<lammpsplugin_factory2 *>(&make_compute<ComputeEpiCellStrain>);
  register_plugin(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "epicell/pressure";
  plugin.info = "EpiCell2D internal growth pressure of ring cells";
  plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(&make_fix<FixEpiCellPressure>);
  register_plugin(&plugin, lmp);

  plugin.name = "epicell/divide";
  plugin.info = "EpiCell2D division, death and topology insertion of ring cells";
  plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2 *>(&make_fix<FixEpiCellDivide>);
  register_plugin(&plugin, lmp);
}

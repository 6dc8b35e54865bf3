/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

// libFuzzer harness: any text given to the parameter-file parser either parses, with every
// value finite and every key one the styles read, or raises ParamError; never a crash,
// a hang or another exception. Built and run by tools/fuzz/run.sh.
#include "params/param_file.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const std::string text(reinterpret_cast<const char *>(data), size);
  try {
    const EpiCell::ParamFile p(text, "fuzz.params");
    // the cell names of the seed files (potentials/*.params, tools/fuzz/run.sh)
    for (const char *name : {"stiff", "soft", "a", "b"})
      for (const char *key : {"K", "P", "beads", "radius"})
        if (p.cell_has(name, key) && !std::isfinite(p.cell(name, key))) std::abort();
    (void) p.pair_or("a", "b", "kR", 0.0);
  } catch (const EpiCell::ParamError &) {
  }
  return 0;
}

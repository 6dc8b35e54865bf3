/* ----------------------------------------------------------------------
   EpiCell2D for LAMMPS: growing 2D epithelial tissue as rings of beads.
   Copyright (2026) the EpiCell2D developers. This software is distributed
   under the GNU General Public License, version 2 (see LICENSE).
------------------------------------------------------------------------- */

#include "params/param_file.h"

#include <gtest/gtest.h>

using EpiCell::ParamError;
using EpiCell::ParamFile;

TEST(ParamFile, ReadsCellAndSymmetricPairValuesAndUnits)
{
  const ParamFile p("# DATE: 2026-12-13 UNITS: micro\n"
                    "cell stiff K 4000   # nN/um\n"
                    "cell soft  K 1.0e3\n"
                    "pair stiff soft kR 1e4\n",
                    "test.params");
  EXPECT_EQ(p.units(), "micro");
  EXPECT_DOUBLE_EQ(p.cell("stiff", "K"), 4000.0);
  EXPECT_DOUBLE_EQ(p.cell("soft", "K"), 1000.0);
  EXPECT_DOUBLE_EQ(p.pair("soft", "stiff", "kR"), 1.0e4);
  EXPECT_DOUBLE_EQ(p.pair("stiff", "soft", "kR"), 1.0e4);
  EXPECT_DOUBLE_EQ(p.cell_or("soft", "P0", -1.0), -1.0);
  EXPECT_FALSE(p.pair_has("soft", "soft", "kR"));
}

TEST(ParamFile, ErrorsNameTheFileLineAndProblem)
{
  try {
    ParamFile("cell stiff K 4000\ncell stiff K oops\n", "x.params");
    FAIL() << "no error for a non-number";
  } catch (ParamError &e) {
    EXPECT_NE(std::string(e.what()).find("x.params:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParamFile("cell stiff K 1\ncell stiff K 2\n", "d"), ParamError);
  EXPECT_THROW(ParamFile("celll stiff K 1\n", "d"), ParamError);
  EXPECT_THROW(ParamFile("pair a b kR\n", "d"), ParamError);
  const ParamFile p("cell a K 1\n", "m.params");
  try {
    p.cell("a", "Pmax");
    FAIL();
  } catch (ParamError &e) {
    EXPECT_NE(std::string(e.what()).find("Pmax"), std::string::npos);
  }
}

// A misspelt key would be ignored and the style would use its default; nan or inf would
// flow into the forces: both are refused where they are written.
TEST(ParamFile, UnknownKeysAndNonFiniteValuesAreRefused)
{
  const auto message = [](const std::string &text) {
    try {
      ParamFile(text, "k.params");
    } catch (ParamError &e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("cell stiff Pmx 100\n").find("unknown cell key 'Pmx'"), std::string::npos);
  EXPECT_NE(message("cell stiff K 1\npair a b kr 1\n").find("k.params:2: unknown pair key 'kr'"),
            std::string::npos);
  EXPECT_NE(message("cell stiff P0 nan\n").find("not a finite number"), std::string::npos);
  EXPECT_NE(message("cell stiff K inf\n").find("not a finite number"), std::string::npos);
  EXPECT_NO_THROW(ParamFile("cell stiff P 100\ncell stiff mass 1000\npair a b mu 0\n", "ok"));
}

# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The tests run this checkout's epicell2d (tools/epicell2d), found through PYTHONPATH
(tests/CMakeLists.txt sets PYTHONPATH=<checkout>/tools): never a copy installed
elsewhere, which may be older than the code under test."""

from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[2] / "tools" / "epicell2d"


def pytest_configure(config):
    try:
        import epicell2d
        found = Path(epicell2d.__file__).resolve().parent
    except ImportError:
        found = None
    if found != PACKAGE:
        raise pytest.UsageError(
            f"these tests need the checkout's package {PACKAGE}, but import epicell2d finds "
            f"{found or 'nothing'}: run them with PYTHONPATH={PACKAGE.parent} (as CTest does)")

# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""The package builds and installs the ecosystem's way, offline: tools/pyproject.toml
with Debian's setuptools (pip --no-build-isolation --no-index --no-deps) into a fresh
virtual environment, which then has both console scripts and the whole package. The
build runs on a copy, so that the checkout gets no build/ or egg-info."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

TOOLS = Path(__file__).resolve().parents[2] / "tools"
PACKAGE = TOOLS / "epicell2d"


def sources(folder):
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*.py") if "__pycache__" not in p.parts)


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    where = tmp_path_factory.mktemp("packaging")
    src = where / "src"
    src.mkdir()
    shutil.copy(TOOLS / "pyproject.toml", src)
    shutil.copytree(PACKAGE, src / "epicell2d", ignore=shutil.ignore_patterns("__pycache__"))
    # the installed copy alone: no checkout on the import path
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PIP_REQUIRE_VIRTUALENV")}
    env["PIP_NO_INPUT"] = "1"
    root = where / "venv"
    made = subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(root)], env=env,
                          capture_output=True, text=True, timeout=300)
    assert made.returncode == 0, f"python3 -m venv failed (Debian: apt-get install python3-venv):\n{made.stderr}"
    pip = subprocess.run([str(root / "bin" / "pip"), "install", "--no-build-isolation", "--no-index", "--no-deps",
                          "--disable-pip-version-check", str(src)], cwd=where, env=env,
                         capture_output=True, text=True, timeout=300)
    assert pip.returncode == 0, f"pip install failed:\n{pip.stdout}\n{pip.stderr}"
    return root, where, env


def run(venv, program, *args):
    root, where, env = venv
    result = subprocess.run([str(root / "bin" / program), *args], cwd=where, env=env, capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_console_script_epicell_analyse_names_its_subcommands(venv):
    text = run(venv, "epicell-analyse", "--help")
    assert text.startswith("usage: epicell-analyse")
    for command in ("snapshot", "areas", "forces", "growth", "neighbours", "orientation"):
        assert command in text


def test_console_script_epicell_cells_names_its_subcommands(venv):
    text = run(venv, "epicell-cells", "--help")
    assert text.startswith("usage: epicell-cells") and "molecule" in text and "data" in text
    assert "bond" in run(venv, "epicell-cells", "molecule", "--n", "6")


def test_the_installed_package_is_the_whole_package(venv):
    root = venv[0]
    where = Path(run(venv, "python", "-c", "import epicell2d, epicell2d.cli.analyse, epicell2d.cli.cells; "
                                           "print(epicell2d.__file__)").strip()).parent
    assert where.is_relative_to(root), f"import epicell2d found {where}, not the copy in {root}"
    assert sources(where) == sources(PACKAGE)
    version = run(venv, "python", "-c", "import importlib.metadata as m, epicell2d; "
                                        "print(m.version('epicell2d'), epicell2d.__version__)").split()
    assert version[0] == version[1]
    assert "usage: epicell-cells" in run(venv, "python", "-m", "epicell2d.cli.cells", "--help")

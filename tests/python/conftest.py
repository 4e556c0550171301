"""Shared set-up of the Python tests (run by CTest as `python_tests`; see CMakeLists.txt here).

Environment (set by CTest; the defaults suit a run from the source tree with PYTHONPATH set):
  MOORSIM_PYTHON_PACKAGE_DIR  the build's package folder; when set, moorsim must come from there
  MOORSIM_SHARED_DIR          the shared reference folder (default: <project>/../shared)
  MOORSIM_SOURCE_DIR          the project root (default: two folders up from here)
"""

import os
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

import moorsim  # noqa: E402

SOURCE_DIR = Path(os.environ.get("MOORSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SHARED_DIR = Path(os.environ.get("MOORSIM_SHARED_DIR", SOURCE_DIR.parent / "shared"))

OC3_MAP_DECK = SHARED_DIR / "validation" / "map" / "OC3Hywind_MAP.dat"
OC4_MAP_DECK = SHARED_DIR / "validation" / "map" / "OC4DeepCwindSemi_MAP.dat"
OC3_MOORDYN_DECK = SHARED_DIR / "validation" / "oc3-hywind" / "lines.txt"
OC3_DEPTH = 320.0


def pytest_configure(config):
    # The suite tests the build it was registered with, never a stale installed copy.
    package_dir = os.environ.get("MOORSIM_PYTHON_PACKAGE_DIR")
    if package_dir:
        imported = Path(moorsim.__file__).resolve().parent
        expected = (Path(package_dir) / "moorsim").resolve()
        if imported != expected:
            raise pytest.UsageError(f"moorsim was imported from {imported}, expected {expected}")


@pytest.fixture(scope="session")
def oc3():
    """The OC3-Hywind MAP deck (three chains) in 320 m of water."""
    return moorsim.System.from_file(OC3_MAP_DECK, depth=OC3_DEPTH)


@pytest.fixture(scope="session")
def oc3_lines():
    """The OC3-Hywind MoorDyn deck (lumped-mass data, 20 segments per line)."""
    return moorsim.System.from_file(OC3_MOORDYN_DECK)

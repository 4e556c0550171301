"""Errors: library exceptions arrive as moorsim.Error subclasses carrying the library's message,
with "file:line:" for input errors.
"""

import re

import numpy as np
import pytest

import moorsim
from conftest import OC3_MAP_DECK, OC3_MOORDYN_DECK

# The start of a located message: "file:line: ".
LOCATED = r"^{}:\d+: "


def test_hierarchy():
    assert issubclass(moorsim.InputError, moorsim.Error)
    assert issubclass(moorsim.SolverError, moorsim.Error)
    assert issubclass(moorsim.Error, Exception)
    assert moorsim.errors.InputError is moorsim.InputError


def test_malformed_string_names_file_and_line():
    text = OC3_MAP_DECK.read_text(encoding="latin-1").replace("902.2", "902.2x", 1)
    with pytest.raises(moorsim.InputError, match=LOCATED.format(re.escape("bad.dat"))) as info:
        moorsim.System.from_string(text, depth=320, name="bad.dat")
    error = info.value
    assert error.file == "bad.dat"
    assert isinstance(error.line, int) and error.line > 0
    assert str(error) == f"bad.dat:{error.line}: {error.detail}"
    assert "902.2x" in str(error)


def test_malformed_file_names_file_and_line(tmp_path):
    path = tmp_path / "broken.txt"
    text = OC3_MOORDYN_DECK.read_text(encoding="latin-1")
    path.write_text(text.replace("main       1        4", "main       1        99"), encoding="latin-1")
    with pytest.raises(moorsim.InputError, match=LOCATED.format(re.escape(str(path)))) as info:
        moorsim.System.from_file(path)
    assert info.value.file == str(path)
    assert "99" in info.value.detail


def test_missing_file():
    with pytest.raises(moorsim.InputError, match="no-such-deck.dat"):
        moorsim.System.from_file("no-such-deck.dat")


def test_map_deck_without_depth():
    with pytest.raises(moorsim.InputError, match="depth"):
        moorsim.System.from_file(OC3_MAP_DECK)


def test_unrecognised_and_empty_text():
    with pytest.raises(moorsim.InputError, match="unrecognised deck format"):
        moorsim.System.from_string("hello\nworld\n", name="x.txt")
    with pytest.raises(moorsim.InputError, match=r"^x\.txt:1: the deck is empty"):
        moorsim.System.from_string("  \n", name="x.txt")
    with pytest.raises(moorsim.InputError, match="format"):
        moorsim.System.from_string("x", format="orcaflex")


@pytest.mark.parametrize(
    "offset, pattern",
    [([1, 2, 3], "6 numbers"), ([0, 0, 0, 0, 0, float("nan")], r"offset\[5\]"), ("abc", "offset")],
)
def test_bad_offset(oc3, offset, pattern):
    with pytest.raises(moorsim.InputError, match=pattern):
        oc3.statics(offset)


def test_pose_the_solver_cannot_start_from(oc3):
    # Heave the fairleads (70 m below the reference point) under the seabed.
    with pytest.raises(moorsim.InputError, match="statics"):
        oc3.statics([0, 0, -300, 0, 0, 0])


def test_bad_simulation_arguments(oc3_lines):
    t = np.array([0.0, 0.1, 0.2])
    p = np.tile(oc3_lines.coupled_positions().ravel(), (3, 1))
    with pytest.raises(moorsim.InputError, match=r"positions: expected shape \(3, 9\)"):
        oc3_lines.simulate(t, p[:, :6])
    with pytest.raises(moorsim.InputError, match="increase strictly"):
        oc3_lines.simulate(t[::-1], p)
    with pytest.raises(moorsim.InputError, match="at least 2"):
        oc3_lines.simulate(t[:1], p[:1])
    bad = p.copy()
    bad[1, 4] = np.inf
    with pytest.raises(moorsim.InputError, match="finite"):
        oc3_lines.simulate(t, bad, relax=False)
    sim = moorsim.Simulation(oc3_lines, relax=False)
    with pytest.raises(moorsim.InputError, match="dt"):
        sim.step(0.0, p[0])
    with pytest.raises(moorsim.InputError, match="positions"):
        sim.step(0.1, p[0, :3])


def test_unstable_step_raises_solver_error():
    # A mooring step far above the stable limit makes the explicit integration blow up.
    text = OC3_MOORDYN_DECK.read_text(encoding="latin-1").replace("0.002         dtM", "0.5         dtM")
    system = moorsim.System.from_string(text, name="unstable.txt")
    sim = moorsim.Simulation(system, relax=False)
    with pytest.raises(moorsim.SolverError, match="reduce dtM"):
        for _ in range(200):
            sim.step(0.5, system.coupled_positions())

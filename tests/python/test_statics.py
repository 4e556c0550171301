"""Quasi-static solutions and stiffness of the OC3-Hywind MAP deck through the binding.

Reference figures: ../shared/validation/map/REFERENCE.md, "Exact figures" (OC3-Hywind, depth 320 m,
g = 9.80665, rho = 1025), at the tolerances it states: forces 1e-6 relative, stiffness 1e-4
relative (the figures tests/cli/test_cli_statics.py checks through the command-line tool).
"""

import math

import numpy as np
import pytest

import moorsim
from conftest import OC3_MAP_DECK, OC3_DEPTH, SOURCE_DIR

FORCE_RTOL = 1e-6
STIFFNESS_RTOL = 1e-4

OC3_FAIRLEAD_H = 736939.29014
OC3_FAIRLEAD_V = -535727.991818  # force of the line on the fairlead: downward
OC3_FAIRLEAD_T = 911089.456952
OC3_ANCHOR_T = 736845.19724
OC3_SEABED_LENGTH = 134.7853255
OC3_VESSEL_FZ = -1607183.97545

OC3_SURGE10_LINE1_H = 523648.149881
OC3_SURGE10_LINE1_T = 697894.811227
OC3_SURGE10_LINE2_H = 888744.377891
OC3_SURGE10_LINE2_T = 1062825.93199
OC3_SURGE10_LOAD = {0: -380665.99384, 2: -1627087.80494, 4: 26014771.6595}  # Fx, Fz, My

OC3_STIFFNESS = {
    (0, 0): 4.1181116e04,
    (1, 1): 4.1181116e04,
    (2, 2): 1.1941482e04,
    (0, 4): -2.8154279e06,
    (4, 0): -2.8154278e06,
    (1, 3): 2.8154279e06,
    (3, 1): 2.8154278e06,
    (3, 3): 3.1078489e08,
    (4, 4): 3.1078489e08,
    (5, 5): 1.1566693e07,
}


def test_system_describes_the_deck(oc3):
    assert oc3.format == "map"
    assert oc3.depth == OC3_DEPTH
    assert oc3.num_lines == 3 and oc3.num_points == 6 and oc3.num_coupled == 3
    assert list(oc3.line_ids) == [1, 2, 3]
    assert oc3.point_kinds.count("fixed") == 3 and oc3.point_kinds.count("vessel") == 3
    assert oc3.coupled_positions().shape == (3, 3)
    assert oc3.gravity == pytest.approx(9.80665) and oc3.water_density == pytest.approx(1025.0)
    assert "OC3Hywind_MAP.dat" in repr(oc3)


def test_reference_position(oc3):
    res = oc3.statics()
    assert res.converged and res.status == "converged" and res.message == ""
    assert res.fairlead_tension.shape == (3,)
    np.testing.assert_allclose(res.fairlead_tension, OC3_FAIRLEAD_T, rtol=FORCE_RTOL)
    np.testing.assert_allclose(res.anchor_tension, OC3_ANCHOR_T, rtol=FORCE_RTOL)
    np.testing.assert_allclose(res.horizontal_tension, OC3_FAIRLEAD_H, rtol=FORCE_RTOL)
    np.testing.assert_allclose(res.vertical_force, OC3_FAIRLEAD_V, rtol=FORCE_RTOL)
    np.testing.assert_allclose(res.seabed_length, OC3_SEABED_LENGTH, rtol=FORCE_RTOL)
    assert res.profile == ["seabed_contact"] * 3
    # The fairlead force is the line's pull on the vessel: down, with magnitude T.
    assert res.fairlead_force.shape == (3, 3)
    np.testing.assert_allclose(np.linalg.norm(res.fairlead_force, axis=1), res.fairlead_tension)
    assert np.all(res.fairlead_force[:, 2] < 0)
    assert res.vessel_load.shape == (6,)
    assert res.vessel_load[2] == pytest.approx(OC3_VESSEL_FZ, rel=FORCE_RTOL)
    # Symmetric system: no net horizontal force or moment.
    np.testing.assert_allclose(res.vessel_load[[0, 1, 3, 4, 5]], 0.0, atol=FORCE_RTOL * OC3_FAIRLEAD_T)


def test_surge_offset(oc3):
    res = oc3.statics(offset=[10, 0, 0, 0, 0, 0])
    assert res.converged
    np.testing.assert_array_equal(res.offset, [10, 0, 0, 0, 0, 0])
    assert res.horizontal_tension[0] == pytest.approx(OC3_SURGE10_LINE1_H, rel=FORCE_RTOL)
    assert res.fairlead_tension[0] == pytest.approx(OC3_SURGE10_LINE1_T, rel=FORCE_RTOL)
    assert res.horizontal_tension[1] == pytest.approx(OC3_SURGE10_LINE2_H, rel=FORCE_RTOL)
    assert res.fairlead_tension[2] == pytest.approx(OC3_SURGE10_LINE2_T, rel=FORCE_RTOL)
    for k, value in OC3_SURGE10_LOAD.items():
        assert res.vessel_load[k] == pytest.approx(value, rel=FORCE_RTOL)


def test_offset_angles_are_degrees(oc3):
    # Yaw 90 degrees turns fairlead 1 at (5.2, 0, -70) in the vessel frame to (0, 5.2, -70).
    res = oc3.statics(offset=[0, 0, 0, 0, 0, 90])
    np.testing.assert_allclose(res.fairlead_position[0], [0.0, 5.2, -70.0], atol=1e-12)
    np.testing.assert_allclose(
        oc3.coupled_positions([0, 0, 0, 0, 0, 90])[0], [0.0, 5.2, -70.0], atol=1e-12
    )
    # A pitch of 1 degree moves the fairlead 70 m below the reference point by 70 sin(1 deg) in x.
    res = oc3.statics(offset=[0, 0, 0, 0, 1, 0])
    pitch = math.radians(1.0)
    assert res.fairlead_position[0, 0] == pytest.approx(5.2 * math.cos(pitch) - 70.0 * math.sin(pitch))


def test_stiffness(oc3):
    k = oc3.stiffness()
    assert k.shape == (6, 6)
    assert k[0, 0] == pytest.approx(41181.116, rel=STIFFNESS_RTOL)
    for (i, j), value in OC3_STIFFNESS.items():
        assert k[i, j] == pytest.approx(value, rel=STIFFNESS_RTOL), (i, j)
    # The stiffness depends on the offset (the lines are nonlinear springs).
    assert oc3.stiffness([10, 0, 0, 0, 0, 0])[0, 0] != pytest.approx(k[0, 0], rel=1e-3)


def test_from_string_equals_from_file(oc3):
    text = OC3_MAP_DECK.read_text(encoding="latin-1")
    same = moorsim.System.from_string(text, depth=OC3_DEPTH, name=str(OC3_MAP_DECK))
    assert same.format == "map"
    a, b = oc3.statics([3, -2, 1, 0.5, -1, 4]), same.statics([3, -2, 1, 0.5, -1, 4])
    for name in ("fairlead_tension", "anchor_tension", "fairlead_force", "anchor_force",
                 "seabed_length", "vessel_load", "point_positions"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)
    np.testing.assert_array_equal(oc3.stiffness(), same.stiffness())
    explicit = moorsim.System.from_string(text, depth=OC3_DEPTH, format="MAP")
    np.testing.assert_array_equal(explicit.statics().fairlead_tension, oc3.statics().fairlead_tension)


def test_line_profile_runs_from_anchor_to_fairlead(oc3):
    res = oc3.statics([10, 0, 0, 0, 0, 0])
    for k in range(3):
        xyz = res.line_profile(k, samples=30)
        assert xyz.shape == (30, 3)
        np.testing.assert_allclose(xyz[0], res.anchor_position[k], atol=1e-6)
        np.testing.assert_allclose(xyz[-1], res.fairlead_position[k], atol=1e-6)
        assert np.all(xyz[:, 2] >= -OC3_DEPTH - 1e-9)
        tension = res.line_profile_tension(k, samples=30)
        assert tension[-1] == pytest.approx(res.fairlead_tension[k], rel=1e-9)
    assert np.array_equal(res.line_profile(-1), res.line_profile(2))
    with pytest.raises(IndexError):
        res.line_profile(3)


def test_non_convergence_is_reported_not_raised():
    # A deck with a free connection point: one Newton iteration is not enough at an offset.
    deck = SOURCE_DIR / "tests" / "data" / "map" / "oc3_two_segment.dat"
    system = moorsim.System.from_file(deck, depth=OC3_DEPTH)
    assert system.statics().converged
    res = system.statics([15, 0, 0, 0, 0, 0], max_iterations=1)
    assert not res.converged
    assert res.status == "max_iterations"
    assert res.iterations == 1 and res.residual > 1e-6
    with pytest.raises(moorsim.InputError, match="max_iterations"):
        system.statics(max_iterations=0)


def test_equilibrium_of_the_lumped_mass_model(oc3_lines):
    eq = oc3_lines.equilibrium()
    assert eq.converged, eq.message
    assert len(eq.node_positions) == 3
    assert all(r.shape == (21, 3) for r in eq.node_positions)
    assert eq.fairlead_tension.shape == (3,)
    # End nodes sit on the points; the discretised tension is close to the catenary's.
    np.testing.assert_allclose(eq.node_positions[0][-1], oc3_lines.coupled_positions()[0])
    catenary = oc3_lines.statics()
    np.testing.assert_allclose(eq.fairlead_tension, catenary.fairlead_tension, rtol=0.02)
    shifted = oc3_lines.equilibrium([10, 0, 0, 0, 0, 0])
    assert shifted.converged
    assert shifted.fairlead_tension[0] < eq.fairlead_tension[0] < shifted.fairlead_tension[1]


def test_statics_sweep(oc3, capsys):
    offsets = [[x, 0, 0, 0, 0, 0] for x in (-10.0, 0.0, 10.0)]
    calls = []
    results = moorsim.statics_sweep(oc3, offsets, progress=calls.append)
    assert calls == [0.0, 1 / 3, 2 / 3, 1.0]
    for offset, res in zip(offsets, results):
        np.testing.assert_array_equal(res.fairlead_tension, oc3.statics(offset).fairlead_tension)
    assert capsys.readouterr().err == ""  # None: stderr is not a terminal here
    moorsim.statics_sweep(oc3, offsets, progress=True, max_iterations=100)
    err = capsys.readouterr().err
    assert err.startswith("\rstatics sweep [") and "100%" in err and err.endswith("\n"), repr(err)
    assert moorsim.statics_sweep(oc3, [], progress=False) == []

"""The quasi-static platform equilibrium through the binding (System.platform_equilibrium, RigidBody,
moorsim.platform.thrust_sweep, moorsim.plot.plot_thrust_sweep): the OC3-Hywind spar of examples/oc3/oc3_spar_body.txt
on the OC3 MAP deck's lines.

The balance is checked independently of the solver: System.statics() at the returned offset gives the lines' load, and
the spar's weight, buoyancy and waterplane written out here with the thrust must cancel it.
"""

import math

import numpy as np
import pytest

import moorsim
from conftest import SOURCE_DIR

BODY_FILE = SOURCE_DIR / "examples" / "oc3" / "oc3_spar_body.txt"
HUB_HEIGHT = 90.0
# The solver stops at 1e-3 N and 1e-3 N m; the independent sum adds round-off of loads of 1e8 N and 1e10 N m.
BALANCE_FORCE_TOL = 1e-2  # N
BALANCE_MOMENT_TOL = 1.0  # N m


@pytest.fixture(scope="module")
def system(oc3):
    return oc3


@pytest.fixture(scope="module")
def body():
    return moorsim.RigidBody.from_file(BODY_FILE)


def rotation(roll, pitch, yaw):
    cx, sx, cy, sy, cz, sz = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw),
                              math.sin(yaw))
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx


def spar_load(body, offset, system):
    g, rho = 9.80665, 1025.0
    q = np.r_[offset[:3], np.radians(offset[3:])]
    r = rotation(*q[3:])
    load = np.zeros(6)
    for force, arm in ((np.array([0, 0, -body.mass * g]), r @ body.center_of_gravity),
                       (np.array([0, 0, rho * g * body.volume]), r @ body.center_of_buoyancy)):
        load[:3] += force
        load[3:] += np.cross(arm, force)
    i_wp = math.pi * 6.5 ** 4 / 64  # the body file's waterplane: a 6.5 m circle
    load[2] -= rho * g * body.waterplane_area * q[2]
    load[3] -= rho * g * i_wp * q[3]
    load[4] -= rho * g * i_wp * q[4]
    return load


def test_equilibrium_balances_with_independent_loads(system, body):
    load = moorsim.platform.thrust_load(1.0e6, HUB_HEIGHT)
    assert load == [1.0e6, 0.0, 0.0, 0.0, 9.0e7, 0.0]
    r = system.platform_equilibrium(body, load)
    assert r.converged and r.status == "converged", r.message
    assert r.force_residual <= 1e-3 and r.moment_residual <= 1e-3
    lines = system.statics(r.offset).vessel_load
    net = np.asarray(lines) + spar_load(body, np.asarray(r.offset), system) + np.asarray(load)
    assert np.abs(net[:3]).max() < BALANCE_FORCE_TOL and np.abs(net[3:]).max() < BALANCE_MOMENT_TOL, net
    np.testing.assert_allclose(r.fairlead_tension, system.statics(r.offset).fairlead_tension, rtol=1e-9)
    np.testing.assert_allclose(r.mooring_stiffness, system.stiffness(r.offset), rtol=1e-9, atol=1e-3)
    k = r.stiffness
    assert k.shape == (6, 6)
    assert k[2, 2] - r.mooring_stiffness[2, 2] == pytest.approx(1025.0 * 9.80665 * body.waterplane_area, rel=1e-9)
    np.testing.assert_allclose(r.mooring_load + r.body_load + r.external_load, r.net_load, atol=1e-6)


def test_body_from_keywords_equals_the_file(system, body):
    same = moorsim.RigidBody(mass=body.mass, center_of_gravity=body.center_of_gravity, volume=body.volume,
                             center_of_buoyancy=body.center_of_buoyancy, waterplane_area=body.waterplane_area,
                             waterplane_moments=[math.pi * 6.5 ** 4 / 64] * 2 + [0])
    a = system.platform_equilibrium(body, moorsim.platform.thrust_load(5e5, HUB_HEIGHT))
    b = system.platform_equilibrium(same, moorsim.platform.thrust_load(5e5, HUB_HEIGHT))
    np.testing.assert_allclose(a.offset, b.offset, rtol=1e-9, atol=1e-9)


def test_thrust_sweep_and_its_plot(system, body, tmp_path):
    sweep = moorsim.platform.thrust_sweep(system, body, [0.5e6, 1.0e6, 1.5e6, 2.0e6], hub_height=HUB_HEIGHT)
    assert sweep.offset.shape == (4, 6) and sweep.fairlead_tension.shape == (4, 3)
    assert np.all(np.diff(sweep.offset[:, 0]) > 0) and np.all(np.diff(sweep.offset[:, 4]) > 0)
    assert np.all(np.diff(sweep.fairlead_tension[:, 1]) > 0)  # line 2, anchored upwind, tightens
    assert np.all(np.diff(sweep.fairlead_tension[:, 0]) < 0)  # line 1, downwind, slackens
    # Each thrust alone (from the zero pose) reaches the same equilibrium as the warm-started sweep.
    alone = system.platform_equilibrium(body, moorsim.platform.thrust_load(1.5e6, HUB_HEIGHT))
    np.testing.assert_allclose(alone.offset, sweep.offset[2], rtol=1e-8, atol=1e-8)
    # The lines repeat every 120 degrees: a thrust toward 120 degrees moves the spar as far along that heading. Not
    # exactly: the waterplane terms are linear in roll and pitch, and a 7 degree tilt about the 210 degree axis has
    # angles that differ from the rotated ones at second order (0.4 %), which shifts the waterplane moment by about
    # 800 N m, the tilt by 5e-7 rad and the fairleads 70 m down by 4e-5 m.
    side = system.platform_equilibrium(body, moorsim.platform.thrust_load(1.0e6, HUB_HEIGHT, direction=120.0))
    assert side.converged, side.message
    c, s = math.cos(math.radians(120)), math.sin(math.radians(120))
    np.testing.assert_allclose(side.offset[:2], [sweep.offset[1, 0] * c, sweep.offset[1, 0] * s], atol=1e-4)
    np.testing.assert_allclose(side.fairlead_tension[[1, 2, 0]], sweep.fairlead_tension[1], rtol=1e-5)
    ax_offset, ax_tension = moorsim.plot.plot_thrust_sweep(sweep)
    assert len(ax_offset.lines) == 2 and len(ax_tension.lines) == 3
    np.testing.assert_allclose(ax_offset.lines[0].get_ydata(), sweep.offset[:, 0])
    ax_offset.figure.savefig(tmp_path / "sweep.png")
    assert (tmp_path / "sweep.png").stat().st_size > 0


def test_bad_inputs_raise(system, body):
    with pytest.raises(moorsim.InputError, match="body mass must be a finite number >= 0, got -1"):
        moorsim.RigidBody(mass=-1.0)
    with pytest.raises(moorsim.InputError, match="external load FX must be finite"):
        system.platform_equilibrium(body, [math.nan, 0, 0, 0, 0, 0])
    with pytest.raises(moorsim.InputError, match="load: expected 6 numbers, got 2"):
        system.platform_equilibrium(body, [1, 2])
    with pytest.raises(moorsim.InputError, match="center_of_gravity: expected 3 numbers"):
        moorsim.RigidBody(mass=1.0, center_of_gravity=[0, 0])
    with pytest.raises(moorsim.InputError, match="not both"):
        moorsim.RigidBody(waterplane_area=1.0, hydrostatic_stiffness=np.eye(6))
    with pytest.raises(moorsim.InputError, match="PlatformOptions::max_iterations must be at least 1"):
        system.platform_equilibrium(body, None, max_iterations=0)
    with pytest.raises(moorsim.InputError, match="cannot open file"):
        moorsim.RigidBody.from_file(BODY_FILE.parent / "does-not-exist")
    # A buoy on one vertical line ending at its reference point: nothing restores its yaw.
    deck = moorsim.System.from_string(
        "--- LINE DICTIONARY ---\nLineType Diam MassDenInAir EA CB CIntDamp Ca Cdn Cdt\n(-) (m) (kg/m) (N) (-) (-) (-) (-) (-)\n"
        "chain 0.05 50 1e9 0 0 0 0 0\n--- NODE PROPERTIES ---\nID Attachment X Y Z M B FX FY FZ\n"
        "(-) (-) (m) (m) (m) (kg) (m^3) (N) (N) (N)\n1 fix 0 0 depth 0 0 # # #\n2 vessel 0 0 -10 0 0 # # #\n"
        "--- LINE PROPERTIES ---\nID LineType UnstrLen NodeAnch NodeFair Flags\n(-) (-) (m) (-) (-) (-)\n"
        "1 chain 80 1 2\n--- SOLVER OPTIONS ---\nOption\n(-)\n", depth=100)
    buoy = moorsim.RigidBody(mass=1000, volume=20, waterplane_area=5, waterplane_moments=[2, 2, 0])
    with pytest.raises(moorsim.InputError, match="no restoring stiffness in yaw"):
        deck.platform_equilibrium(buoy)

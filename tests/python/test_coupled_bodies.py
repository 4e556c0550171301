"""Coupled and pinned bodies through moorsim.Module (issue 18): the `bodies` motions in, the
body_forces and body_moments out (docs/theory.md, Section 16, (R14), (R15))."""

import math

import numpy as np
import pytest

import moorsim
from conftest import SOURCE_DIR

# A coupled body with no mass or volume of its own at yaw 15 degrees on three 10-segment lines (points 1, 3, 5 on it;
# tests/data/moordyn/coupled_body.dat, the C API tests' deck too), and the same lines with their fairleads as coupled
# points where the body puts them.
BODY_DECK = (SOURCE_DIR / "tests" / "data" / "moordyn" / "coupled_body.dat").read_text()
FAIRLEADS = np.array([[float(v) for v in row.split()[2:5]] for row in BODY_DECK.splitlines() if row.split()[1:2] == ["Body1"]])
YAW = math.radians(15.0)
ATTITUDE = np.array([[math.cos(YAW), -math.sin(YAW), 0.0], [math.sin(YAW), math.cos(YAW), 0.0], [0.0, 0.0, 1.0]])
ARMS = FAIRLEADS @ ATTITUDE.T  # the fairleads' offsets from the body's reference point, world frame
BODY_AT = np.array([0.0, 0.0, -6.0])
DT = 0.02
# Round-off of sums of a few forces of 1e4-1e5 N (the two models form the fairleads' positions in
# another order).
ROUND_OFF = 1e-9


def points_deck(fairleads):
    """The body's deck without the body: its fairleads as coupled (Vessel) points at `fairleads`."""
    out, in_bodies, k = [], False, 0
    for row in BODY_DECK.splitlines(keepends=True):
        if row.startswith("---"):
            in_bodies = "BODIES" in row
        if in_bodies:
            continue
        fields = row.split()
        if fields[1:2] == ["Body1"]:
            f = fairleads[k]
            k += 1
            row = f"{fields[0]} Vessel {f[0]!r} {f[1]!r} {f[2]!r} 0 0 0 0\n"
        out.append(row)
    return "".join(out)


def position(t):
    return BODY_AT + np.array([2.0 * math.sin(t), 0.0, 0.5 * math.sin(t)])


def velocity(t):
    return np.array([2.0 * math.cos(t), 0.0, 0.5 * math.cos(t)])


def test_coupled_body_moves_its_lines_as_its_fairleads_and_carries_their_load():
    body = moorsim.System.from_string(BODY_DECK, name="body.dat")
    points = moorsim.System.from_string(points_deck(ARMS + BODY_AT), name="points.dat")
    mb = moorsim.Module(body, coupling_step=DT, relax=False)
    mp = moorsim.Module(points, coupling_step=DT, relax=False)

    def motion(t):
        return [{"position": position(t), "velocity": velocity(t), "orientation": ATTITUDE}]

    for n in range(25):
        t = n * DT
        times = [t, t + DT]
        mb.update_states(t, times, [np.zeros((0, 3))] * 2, bodies=[motion(t), motion(t + DT)])
        mp.update_states(
            t, times, [ARMS + position(s) for s in times], [np.tile(velocity(s), (3, 1)) for s in times]
        )
    end = 25 * DT
    yb = mb.calc_output(end, np.zeros((0, 3)), bodies=motion(end))
    yp = mp.calc_output(end, ARMS + position(end), np.tile(velocity(end), (3, 1)))
    assert yb.body_forces.shape == (1, 3)
    scale = np.abs(yp.coupled_forces).max()
    np.testing.assert_allclose(yb.body_forces[0], yp.coupled_forces.sum(axis=0), rtol=0, atol=ROUND_OFF * scale)
    moment = np.cross(ARMS, yp.coupled_forces).sum(axis=0)
    np.testing.assert_allclose(yb.body_moments[0], moment, rtol=0, atol=10 * ROUND_OFF * scale)
    for a, b in zip(yb.node_positions, yp.node_positions):
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-9)


def test_bad_body_motions_raise():
    body = moorsim.System.from_string(BODY_DECK, name="body.dat")
    m = moorsim.Module(body, relax=False)
    with pytest.raises(moorsim.InputError, match="one motion per coupled body and rod"):
        m.calc_output(0.0, np.zeros((0, 3)), bodies=[])
    with pytest.raises(moorsim.InputError, match="'position' is required"):
        m.calc_output(0.0, np.zeros((0, 3)), bodies=[{}])
    with pytest.raises(moorsim.InputError, match="not a rotation"):
        m.calc_output(0.0, np.zeros((0, 3)), bodies=[{"position": BODY_AT, "orientation": 2 * np.eye(3)}])

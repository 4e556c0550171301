"""moorsim.moordyn, MoorDyn's Python API on moorsim: a script written for MoorDyn's ``moordyn``
package prints the same tensions as the same run through moorsim's own Simulation, and the
functions keep MoorDyn's return shapes and error codes."""

import math

import numpy as np
import pytest

import moorsim
import moorsim.moordyn as moordyn
import test_coupled_bodies
from conftest import SHARED_DIR, SOURCE_DIR

DT = 0.01
STEPS = 200


@pytest.fixture
def deck(tmp_path):
    """The bundled OC3 deck with 10 segments per line and 3 s of relaxation, in a folder of its
    own (the drop-in writes lines.out beside it)."""
    text = (SOURCE_DIR / "examples" / "oc3" / "lines.txt").read_text()
    text = text.replace("902.2     20", "902.2     10").replace("100.0         TmaxIC", "3.0 TmaxIC")
    path = tmp_path / "lines.txt"
    path.write_text(text)
    return path


def surge(x0, t):
    """Every coupled point surging 4 m with a 20 s period: positions and velocities at t."""
    w = 2.0 * math.pi / 20.0
    x, v = list(x0), [0.0] * len(x0)
    for i in range(0, len(x0), 3):
        x[i] += 4.0 * math.sin(w * t)
        v[i] = 4.0 * w * math.cos(w * t)
    return x, v


def moordyn_script(md, path):
    """A driver as written for MoorDyn's Python package: the lines printed at the end."""
    system = md.Create(str(path))
    x0 = []
    for p in range(1, md.GetNumberPoints(system) + 1):
        point = md.GetPoint(system, p)
        if md.GetPointType(point) == md.POINT_TYPE_COUPLED:
            x0 += list(md.GetPointPos(point))
    assert md.NCoupledDOF(system) == len(x0)
    assert md.Init(system, x0, [0.0] * len(x0)) == 0
    t = 0.0
    for _ in range(STEPS):
        x, v = surge(x0, t)
        forces = md.Step(system, x, v, t, DT)
        t += DT
    printed = [
        "FAIRTEN%d %.17g" % (l, md.GetLineFairTen(md.GetLine(system, l)))
        for l in range(1, md.GetNumberLines(system) + 1)
    ]
    printed.append("FX %.17g" % forces[0])
    assert md.Close(system) == 0
    return printed


def native_script(path):
    """The same run through moorsim's Simulation: each step ends at x + v dt moving at v."""
    system = moorsim.System.from_file(path)
    x0 = list(system.coupled_positions().ravel())
    sim = moorsim.Simulation(system, np.reshape(x0, (-1, 3)), np.zeros((len(x0) // 3, 3)))
    t = 0.0
    for _ in range(STEPS):
        x, v = surge(x0, t)
        end = np.array(x) + np.array(v) * DT
        forces = sim.step(DT, end.reshape(-1, 3), np.reshape(v, (-1, 3)))
        t += DT
    printed = [
        "FAIRTEN%d %.17g" % (i, f) for i, f in zip(system.line_ids, sim.fairlead_tensions())
    ]
    printed.append("FX %.17g" % forces[0, 0])
    return printed


def test_a_moordyn_script_prints_the_native_tensions(deck):
    printed = moordyn_script(moordyn, deck)
    assert printed == native_script(deck)
    assert float(printed[0].split()[1]) > 5e5  # OC3's fairlead tension, about 900 kN


def test_return_shapes_and_codes(deck):
    system = moordyn.Create(str(deck))
    assert moordyn.NCoupledDOF(system) == 9
    assert moordyn.GetNumberLines(system) == 3 and moordyn.GetNumberPoints(system) == 6
    assert moordyn.GetNumberRods(system) == 0 and moordyn.GetNumberBodies(system) == 0
    x0 = [c for p in (4, 5, 6) for c in moordyn.GetPointPos(moordyn.GetPoint(system, p))]
    assert x0 == [5.2, 0.0, -70.0, -2.6, 4.5, -70.0, -2.6, -4.5, -70.0]
    assert moordyn.Init(system, x0, [0.0] * 9) == moordyn.ERRCODE_SUCCESS
    line = moordyn.GetLine(system, 1)
    assert moordyn.GetLineID(line) == 1 and moordyn.GetLineN(line) == 10
    assert moordyn.GetLineNumberNodes(line) == 11
    assert moordyn.GetLineUnstretchedLength(line) == 902.2
    pos = moordyn.GetLineNodePos(line, 10)
    assert isinstance(pos, tuple) and len(pos) == 3
    assert pos == moordyn.GetPointPos(moordyn.GetPoint(system, 4))
    fh, fv, ah, av = moordyn.GetFASTtens(system, 3)
    assert len(fh) == len(av) == 3
    assert math.hypot(fh[0], fv[0]) == pytest.approx(moordyn.GetLineFairTen(line), rel=1e-6)
    assert moordyn.GetLineMaxTen(line) >= moordyn.GetLineFairTen(line)
    attached, end = moordyn.GetPointAttached(moordyn.GetPoint(system, 4), 0)
    assert moordyn.GetLineID(attached) == 1 and end == moordyn.ENDPOINT_B
    assert moordyn.GetDt(system) == 0.002
    # What moorsim lacks: MoorDyn's code, or NotImplementedError for a value.
    assert moordyn.SaveVTK(system, str(deck.with_suffix(".vtp"))) == moordyn.ERRCODE_SUCCESS
    assert "<PolyData>" in deck.with_suffix(".vtp").read_text()
    assert moordyn.SaveLineVTK(line, str(deck.with_name("missing") / "x.vtp")) == (
        moordyn.ERRCODE_INVALID_OUTPUT_FILE
    )
    assert moordyn.ExternalWaveKinInit(system) == moordyn.ERRCODE_NON_IMPLEMENTED
    assert moordyn.GetWaves(system) is None
    tension = moordyn.GetLineNodeTen(line, 5)
    assert isinstance(tension, tuple) and len(tension) == 3 and math.hypot(*tension) > 0.0
    with pytest.raises(moorsim.InputError, match="rod handle is NULL"):
        moordyn.GetRodID(None)
    # Bad indices and closed systems raise moorsim.InputError with the library's message.
    with pytest.raises(moorsim.InputError, match="numbered from 1"):
        moordyn.GetLine(system, 0)
    with pytest.raises(moorsim.InputError, match="node"):
        moordyn.GetLineNodePos(line, 11)
    with pytest.raises(moorsim.InputError, match="coupled DOFs"):
        moordyn.Step(system, x0[:3], [0.0] * 3, 0.0, DT)
    assert moordyn.Close(system) == 0
    with pytest.raises(moorsim.InputError, match="closed"):
        moordyn.GetLineFairTen(line)
    with pytest.raises(moorsim.InputError):
        moordyn.Create(str(deck.with_name("missing.txt")))


def test_serialize_and_save_continue_identically(deck, tmp_path):
    system = moordyn.Create(str(deck))
    x0 = [c for p in (4, 5, 6) for c in moordyn.GetPointPos(moordyn.GetPoint(system, p))]
    moordyn.Init(system, x0, [0.0] * 9)
    t = 0.0
    for _ in range(20):
        moordyn.Step(system, *surge(x0, t), t, DT)
        t += DT
    data = moordyn.Serialize(system)
    assert isinstance(data, bytes) and len(data) % 8 == 0
    moordyn.Save(system, str(tmp_path / "state.bin"))
    later = [moordyn.Step(system, *surge(x0, t + k * DT), t + k * DT, DT) for k in range(20)]
    for restore in ("Deserialize", "Load"):
        other = moordyn.Create(str(deck))
        moordyn.Init_NoIC(other, x0, [0.0] * 9)
        if restore == "Deserialize":
            moordyn.Deserialize(other, data)
            assert moordyn.Serialize(other) == data
        else:
            moordyn.Load(other, str(tmp_path / "state.bin"))
        again = [moordyn.Step(other, *surge(x0, t + k * DT), t + k * DT, DT) for k in range(20)]
        assert again == later, restore
        moordyn.Close(other)
    moordyn.Close(system)


def test_bodies_and_rods(tmp_path):
    """md_BodiesAndRods: a free body carrying a rigid and a pinned rod, through MoorDyn's body
    and rod functions."""
    deck = tmp_path / "moordyn.dat"
    source = SHARED_DIR / "validation" / "rtest-moordyn" / "md_BodiesAndRods" / "moordyn.dat"
    deck.write_text(source.read_text())
    system = moordyn.Create(str(deck))
    assert moordyn.NCoupledDOF(system) == 0
    assert moordyn.GetNumberBodies(system) == 1 and moordyn.GetNumberRods(system) == 2
    body = moordyn.GetBody(system, 1)
    assert moordyn.GetBodyID(body) == 1 and moordyn.GetBodyType(body) == moordyn.BODY_TYPE_FREE
    assert moordyn.GetBodyState(body) == ((0.0,) * 6, (0.0,) * 6)  # the deck pose, at rest
    rods = [moordyn.GetRod(system, r) for r in (1, 2)]
    assert [moordyn.GetRodType(r) for r in rods] == [
        moordyn.ROD_TYPE_FIXED,
        moordyn.ROD_TYPE_PINNED,
    ]
    assert [moordyn.GetRodN(r) for r in rods] == [3, 3]
    assert moordyn.GetRodNumberNodes(rods[0]) == 4
    assert moordyn.Init(system, [], []) == moordyn.ERRCODE_SUCCESS
    t = 0.0
    for _ in range(5):
        moordyn.Step(system, [], [], t, DT)
        t += DT
    r, rd = moordyn.GetBodyState(body)
    assert len(r) == len(rd) == 6
    assert r[:3] == moordyn.GetBodyPos(body) and r[3:] == moordyn.GetBodyAngle(body)
    assert rd[:3] == moordyn.GetBodyVel(body) and rd[3:] == moordyn.GetBodyAngVel(body)
    assert len(moordyn.GetBodyForce(body)) == 6
    m = moordyn.GetBodyM(body)
    assert len(m) == 6 and all(len(row) == 6 for row in m)
    assert m[0][0] >= 1e6  # the body's own mass; its rods and lines add theirs
    assert all(m[i][j] == pytest.approx(m[j][i], rel=1e-12, abs=1e-6) for i in range(6) for j in range(6))
    assert moordyn.SaveBodyVTK(body, str(tmp_path / "body.vtp")) == moordyn.ERRCODE_SUCCESS
    assert 'NumberOfPoints="4" NumberOfVerts="0" NumberOfLines="3"' in (tmp_path / "body.vtp").read_text()
    point = moordyn.GetPoint(system, 2)
    assert moordyn.SavePointVTK(point, str(tmp_path / "point.vtp")) == moordyn.ERRCODE_SUCCESS
    assert 'NumberOfPoints="1" NumberOfVerts="1"' in (tmp_path / "point.vtp").read_text()
    # Rod 1 is rigidly on the body from (0, 0, 2) to (0, 0, 15) in its frame: end A is the body's
    # reference point plus its rotated offset, 13 m below end B.
    a, b = moordyn.GetRodNodePos(rods[0], 0), moordyn.GetRodNodePos(rods[0], 3)
    assert math.dist(a, b) == pytest.approx(13.0, rel=1e-12)
    assert len(moordyn.GetRodNodeVel(rods[0], 3)) == 3
    assert len(moordyn.GetRodForce(rods[1])) == 6
    m = moordyn.GetRodM(rods[0])
    assert len(m) == 6 and all(len(row) == 6 for row in m) and m[0][0] > 0.0
    with pytest.raises(moorsim.InputError, match="node"):
        moordyn.GetRodNodePos(rods[0], 4)
    with pytest.raises(moorsim.InputError, match="numbered from 1"):
        moordyn.GetBody(system, 2)
    assert moordyn.Close(system) == 0


def coupled_body_deck(tmp_path, attachment, fairleads=None):
    """test_coupled_bodies.py's massless coupled body with three lines on it (attachment "Body1",
    tests/data/moordyn/coupled_body.dat), or the same lines with coupled points as fairleads
    (attachment "Vessel", at `fairleads`), in a folder of its own."""
    path = tmp_path / attachment / "lines.txt"
    path.parent.mkdir()
    body = attachment == "Body1"
    path.write_text(test_coupled_bodies.BODY_DECK if body else test_coupled_bodies.points_deck(fairleads))
    return path


def test_free_bodies_relax_with_the_lines_at_init(tmp_path):
    """md_float's free body with the deck's TmaxIC raised to 10 s: MoorDyn_Init relaxes it with the
    lines (docs/migration.md), leaving it off its deck pose and at rest."""
    deck = tmp_path / "moordyn.dat"
    source = SHARED_DIR / "validation" / "rtest-moordyn" / "md_float" / "moordyn.dat"
    text = source.read_text()
    assert "0.0      TmaxIC" in text
    deck.write_text(text.replace("0.0      TmaxIC", "10.0      TmaxIC"))
    system = moordyn.Create(str(deck))
    body = moordyn.GetBody(system, 1)
    before, _ = moordyn.GetBodyState(body)
    assert moordyn.Init(system, [], []) == moordyn.ERRCODE_SUCCESS
    after, rates = moordyn.GetBodyState(body)
    assert max(abs(a - b) for a, b in zip(after, before)) > 0.1  # it moved (m or rad)
    assert rates == (0.0,) * 6  # the relaxation ends at rest
    assert moordyn.Close(system) == moordyn.ERRCODE_SUCCESS


def test_a_coupled_body_carries_the_loads_of_its_fairleads(tmp_path):
    """A coupled body driven through moorsim.moordyn with its 6 DOFs (surging and heaving at fixed
    MoorDyn angles a, b, c): its load is that of the same lines with their fairleads as coupled
    points where R = Rx(a) Ry(b) Rz(c) puts them, run through moorsim's own Simulation."""
    fairleads = test_coupled_bodies.FAIRLEADS
    angles = np.array([0.1, -0.05, 0.3])
    a, b, c = angles
    rx = np.array([[1, 0, 0], [0, math.cos(a), -math.sin(a)], [0, math.sin(a), math.cos(a)]])
    ry = np.array([[math.cos(b), 0, math.sin(b)], [0, 1, 0], [-math.sin(b), 0, math.cos(b)]])
    rz = np.array([[math.cos(c), -math.sin(c), 0], [math.sin(c), math.cos(c), 0], [0, 0, 1]])
    arms = fairleads @ (rx @ ry @ rz).T  # the fairleads about the reference point, world frame

    def motion(t):
        return test_coupled_bodies.position(t), test_coupled_bodies.velocity(t)

    body = moordyn.Create(str(coupled_body_deck(tmp_path, "Body1")))
    assert moordyn.NCoupledDOF(body) == 6
    assert moordyn.GetBodyType(moordyn.GetBody(body, 1)) == moordyn.BODY_TYPE_COUPLED
    r0, v0 = motion(0.0)
    assert moordyn.Init(body, [*r0, *angles], [*v0, 0.0, 0.0, 0.0]) == moordyn.ERRCODE_SUCCESS
    points = moorsim.System.from_file(coupled_body_deck(tmp_path, "Vessel", arms + r0))
    sim = moorsim.Simulation(points, arms + r0, np.tile(v0, (3, 1)), relax=False)
    t = 0.0
    for _ in range(25):
        r, v = motion(t)
        loads = moordyn.Step(body, [*r, *angles], [*v, 0.0, 0.0, 0.0], t, DT)
        forces = sim.step(DT, arms + r + v * DT, np.tile(v, (3, 1)))
        t += DT
    assert len(loads) == 6
    scale = np.abs(forces).max()
    assert scale > 1e4  # the lines' weight
    # Round-off of sums of a few forces of 1e4-1e5 N (the two paths place the fairleads by
    # different arithmetic), times the 10 m arms for the moment.
    np.testing.assert_allclose(loads[:3], forces.sum(axis=0), rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(loads[3:], np.cross(arms, forces).sum(axis=0), rtol=0, atol=1e-8 * scale)
    state, rates = moordyn.GetBodyState(moordyn.GetBody(body, 1))
    np.testing.assert_allclose(state[3:], angles, rtol=0, atol=1e-12)
    assert rates[3:] == (0.0, 0.0, 0.0)
    m = moordyn.GetBodyM(moordyn.GetBody(body, 1))
    assert len(m) == 6 and all(len(row) == 6 for row in m)
    assert moordyn.Close(body) == 0

"""Vessel orientations, which turn the line ends clamped at vessel points: Simulation, Module and
System.simulate() on a riser clamped upright at both ends (tests/data/moordyn/clamped_riser.dat),
checked against a deck with the turned direction, against each other, against the C API and for
their input errors.
"""

import ctypes
import math
import os

import numpy as np
import pytest

import moorsim
from conftest import SOURCE_DIR

RISER_DECK = SOURCE_DIR / "tests" / "data" / "moordyn" / "clamped_riser.dat"
DT = 0.01
TOP = np.array([[3.0, 0.0, -1.0]])  # the vessel point 3 m off the anchor in surge
REST = np.zeros((1, 3))
RELATIVE = 1e-9  # the C, C++ and Python paths may round differently
OMEGA = 2 * math.pi / 0.2


def rotation(angle, axis):
    """The rotation by angle (rad) about axis (Rodrigues' formula)."""
    x, y, z = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def relative_difference(a, b):
    return np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(b))


def top(t):
    """The vessel point surging 3 m + 0.5 (1 - cos w t), and its velocity."""
    return (np.array([[3.0 + 0.5 * (1 - math.cos(OMEGA * t)), 0.0, -1.0]]),
            np.array([[0.5 * OMEGA * math.sin(OMEGA * t), 0.0, 0.0]]))


def turn(t):
    """The vessel rolling and pitching by 0.05 + 0.05 sin(w t) rad: shape (1, 3, 3)."""
    return rotation(0.05 + 0.05 * math.sin(OMEGA * t), [1.0, 0.5, 0.0])[np.newaxis]


@pytest.fixture(scope="module")
def riser():
    return moorsim.System.from_file(RISER_DECK)


def held(system, orientations=None, steps=10):
    """A Simulation with the vessel point held, run `steps` coupling steps."""
    sim = moorsim.Simulation(system, TOP, orientations=orientations)
    for _ in range(steps):
        sim.step(DT, TOP, REST)
    return sim


def test_a_clamped_vessel_end_turns_with_the_vessel(riser):
    upright = held(riser)
    rolled = held(riser, rotation(0.1, [1, 0, 0])[np.newaxis])
    # The rolled clamp bends the top: the node below it moves, and the vessel feels a moment about
    # x (the upright riser, leaning in x, has one about y only).
    assert abs(rolled.node_positions(0)[29, 1] - upright.node_positions(0)[29, 1]) > 1e-4
    assert abs(upright.coupled_moments()[0, 0]) < 1e-6 * abs(upright.coupled_moments()[0, 1])
    assert abs(rolled.coupled_moments()[0, 0] - upright.coupled_moments()[0, 0]) > 1e3
    # A clamped end B passes minus its end node's moment to the vessel; L1N0M is the root moment.
    np.testing.assert_array_equal(rolled.coupled_moments()[0], -rolled.node_moments(0)[-1])
    assert rolled.channels()["L1N0M"] == pytest.approx(np.linalg.norm(rolled.node_moments(0)[0]),
                                                       rel=1e-12)
    # A yaw about the vertical clamp direction changes nothing.
    yawed = held(riser, rotation(0.7, [0, 0, 1])[np.newaxis])
    np.testing.assert_array_equal(yawed.node_positions(0), upright.node_positions(0))
    np.testing.assert_array_equal(yawed.coupled_moments(), upright.coupled_moments())


def test_turning_the_vessel_equals_turning_the_deck_direction(riser):
    r = rotation(0.12, [1, -0.4, 0.2])
    turned = held(riser, r[np.newaxis])
    text = RISER_DECK.read_text()
    row = "1     B    clamped    0     0     1"
    assert row in text
    d = r @ [0, 0, 1]
    redirected = held(moorsim.System.from_string(
        text.replace(row, f"1 B clamped {d[0]!r} {d[1]!r} {d[2]!r}"), name="riser.dat"))
    assert relative_difference(turned.node_positions(0), redirected.node_positions(0)) <= RELATIVE
    assert relative_difference(turned.node_moments(0), redirected.node_moments(0)) <= RELATIVE
    assert relative_difference(turned.coupled_moments(), redirected.coupled_moments()) <= RELATIVE
    assert abs(turned.coupled_moments()[0, 0]) > 1e3


def test_simulation_module_and_simulate_agree_for_a_rolling_vessel(riser):
    steps = 20
    times = DT * np.arange(steps + 1)
    sim = moorsim.Simulation(riser, top(0.0)[0], orientations=turn(0.0))
    module = moorsim.Module(riser, top(0.0)[0], coupling_step=DT, orientations=turn(0.0))
    np.testing.assert_array_equal(module.orientations, turn(0.0))
    moment = [np.linalg.norm(sim.node_moments(0)[[0, -1]], axis=1)]  # the root's and the top's
    for k in range(1, steps + 1):
        t = times[k - 1]
        p1, v1 = top(times[k])
        sim.step(DT, p1, v1, orientations=turn(times[k]))
        module.update_states(t, [t, times[k]], [top(t)[0], p1], [top(t)[1], v1],
                             orientations=[turn(t), turn(times[k])])
        y = module.calc_output(times[k], p1, v1, orientations=turn(times[k]))
        assert relative_difference(y.node_positions[0], sim.node_positions(0)) <= RELATIVE, k
        assert relative_difference(y.coupled_moments, sim.coupled_moments()) <= RELATIVE, k
        assert relative_difference(y.root_moments[0], sim.node_moments(0)[0]) <= RELATIVE, k
        moment.append(np.linalg.norm(sim.node_moments(0)[[0, -1]], axis=1))
    np.testing.assert_array_equal(module.orientations, turn(times[-1]))
    # The whole run at once: the moment channels of the root and the top at every time.
    moment = np.array(moment)
    positions = np.array([top(t)[0] for t in times])
    velocities = np.array([top(t)[1] for t in times])
    out = riser.simulate(times, positions, velocities, orientations=np.array([turn(t) for t in times]))
    assert relative_difference(out["L1N0M"], moment[:, 0]) <= RELATIVE
    assert relative_difference(out["L1N30M"], moment[:, 1]) <= RELATIVE
    unturned = riser.simulate(times, positions, velocities)
    assert relative_difference(unturned["L1N30M"], moment[:, 1]) > 1e-2


def test_genalpha_outputs_are_those_of_the_orientation_at_the_step_end():
    # GenAlpha at rho_infinity 0 reuses its last Newton evaluation as the outputs at the end of a
    # step; that one was made with the orientation held over the step (its start's).
    riser = moorsim.System.from_string(RISER_DECK.read_text().replace(
        "------------------------- OUTPUTS", "GenAlpha0 tScheme\n------------------------- OUTPUTS"),
        name="riser.dat")
    assert riser.dynamics["scheme"] == "genalpha" and riser.dynamics["rho_infinity"] == 0.0
    dt = 2.0**-7  # times k dt exact, so that simulate() and the steps take the same steps
    sim = moorsim.Simulation(riser, TOP, orientations=turn(0.0))
    simulated = riser.simulate(dt * np.arange(4), [TOP] * 4, [REST] * 4,
                               orientations=np.array([turn(dt * k) for k in range(4)]))
    for k in range(1, 4):
        sim.step(dt, TOP, REST, orientations=turn(dt * k))
        after_step = sim.coupled_moments()
        top_moment = np.linalg.norm(sim.node_moments(0)[-1])
        sim.orientations = turn(dt * k)  # the same orientation: a fresh evaluation
        np.testing.assert_array_equal(after_step, sim.coupled_moments())
        assert simulated["L1N30M"][k] == top_moment


def c_library():
    path = os.environ.get("MOORSIM_C_LIBRARY")
    if not path:
        pytest.skip("MOORSIM_C_LIBRARY (the built libmoorsim_c, set by CTest) is not set")
    lib = ctypes.CDLL(path)
    lib.moorsim_last_error.restype = ctypes.c_char_p
    return lib


def test_the_c_api_gives_the_same_turned_riser(riser):
    lib = c_library()
    h = ctypes.c_void_p()
    doubles = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")

    def check(status):
        assert status == 0, lib.moorsim_last_error().decode()

    for name in ("moorsim_dynamics_set_orientations", "moorsim_dynamics_init",
                 "moorsim_dynamics_step", "moorsim_dynamics_node_position",
                 "moorsim_dynamics_node_moment", "moorsim_dynamics_coupled_moments"):
        getattr(lib, name).restype = ctypes.c_int
    lib.moorsim_dynamics_set_orientations.argtypes = [ctypes.c_void_p, doubles]
    lib.moorsim_dynamics_init.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double,
                                          doubles, doubles]
    lib.moorsim_dynamics_step.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double,
                                          doubles, doubles, ctypes.c_void_p]
    for name in ("moorsim_dynamics_node_position", "moorsim_dynamics_node_moment"):
        getattr(lib, name).argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int, doubles]
    lib.moorsim_dynamics_coupled_moments.argtypes = [ctypes.c_void_p, doubles]
    check(lib.moorsim_system_create_from_file(str(RISER_DECK).encode(), ctypes.c_double(math.nan),
                                              ctypes.byref(h)))
    try:
        sim = moorsim.Simulation(riser, top(0.0)[0], orientations=turn(0.0))
        # C: the orientation row by row (a C-ordered (3, 3) array is), set before init and after
        # each step.
        check(lib.moorsim_dynamics_set_orientations(h, np.ascontiguousarray(turn(0.0))))
        check(lib.moorsim_dynamics_init(h, 0.0, DT, top(0.0)[0].ravel(), np.zeros(3)))
        for k in range(1, 11):
            p1, v1 = top(k * DT)
            sim.step(DT, p1, v1, orientations=turn(k * DT))
            check(lib.moorsim_dynamics_step(h, (k - 1) * DT, DT, p1.ravel(), v1.ravel(), None))
            check(lib.moorsim_dynamics_set_orientations(h, np.ascontiguousarray(turn(k * DT))))
        nodes, moments = np.zeros((31, 3)), np.zeros((31, 3))
        for i in range(31):
            check(lib.moorsim_dynamics_node_position(h, 0, i, nodes[i]))
            check(lib.moorsim_dynamics_node_moment(h, 0, i, moments[i]))
        coupled = np.zeros(3)
        check(lib.moorsim_dynamics_coupled_moments(h, coupled))
        assert relative_difference(nodes, sim.node_positions(0)) <= RELATIVE
        assert relative_difference(moments, sim.node_moments(0)) <= RELATIVE
        assert relative_difference(coupled, sim.coupled_moments()[0]) <= RELATIVE
    finally:
        lib.moorsim_system_destroy(h)


def test_orientations_are_held_until_changed(riser):
    sim = held(riser, steps=0)
    np.testing.assert_array_equal(sim.orientations, np.eye(3)[np.newaxis])
    nodes, moments = np.array(sim.node_positions(0)), sim.coupled_moments()
    r = rotation(0.1, [0, 1, 1])[np.newaxis]
    sim.orientations = r  # at the current time: the outputs follow, the states stay
    np.testing.assert_array_equal(sim.orientations, r)
    np.testing.assert_array_equal(sim.node_positions(0), nodes)
    assert relative_difference(sim.coupled_moments(), moments) > 1e-3
    sim.step(DT, TOP, REST)  # no orientations: the current ones are kept
    np.testing.assert_array_equal(sim.orientations, r)
    sim.orientations = None
    np.testing.assert_array_equal(sim.orientations, np.eye(3)[np.newaxis])
    # The unturned initial state again gives the unturned moments.
    again = held(riser, steps=0)
    again.orientations = r
    again.orientations = None
    np.testing.assert_array_equal(again.coupled_moments(), moments)
    # For a vessel offset: Rz(yaw) Ry(pitch) Rx(roll), angles in degrees.
    np.testing.assert_allclose(riser.coupled_orientations([0, 0, 0, 10, 0, 0]),
                               rotation(math.radians(10), [1, 0, 0])[np.newaxis], atol=1e-15)
    np.testing.assert_allclose(riser.coupled_orientations([1, 2, 3, 10, 20, 30])[0],
                               rotation(math.radians(30), [0, 0, 1])
                               @ rotation(math.radians(20), [0, 1, 0])
                               @ rotation(math.radians(10), [1, 0, 0]), atol=1e-15)


def test_module_checkpoints_keep_the_orientations(riser):
    r = rotation(0.1, [1, 0, 0])[np.newaxis]
    module = moorsim.Module(riser, TOP, coupling_step=DT, orientations=r)

    def run(start, steps):
        for k in range(start, start + steps):
            t = k * DT
            module.update_states(t, [t, t + DT], [TOP, TOP], orientations=[r, r])
        return module.states

    run(0, 3)
    saved = module.save_checkpoint(3 * DT)
    assert moorsim.Module.checkpoint_info(saved)["version"] == 8
    first = run(3, 3)
    other = moorsim.Module(riser, TOP, coupling_step=DT)  # unturned until the restore
    np.testing.assert_array_equal(other.orientations, np.eye(3)[np.newaxis])
    assert other.restore_checkpoint(saved) == pytest.approx(3 * DT)
    np.testing.assert_array_equal(other.orientations, r)
    module = other
    np.testing.assert_array_equal(run(3, 3), first)


@pytest.mark.parametrize("bad, message", [
    (np.eye(3), r"expected shape \(1, 3, 3\), a vessel-to-world rotation matrix for each of the 1 "
                r"coupled point; got \(3, 3\)"),
    (np.full((1, 3, 3), math.nan), r"coupled point 0 \(deck point 2\): not a rotation matrix: it is "
                                   r"not finite"),
    (1.01 * np.eye(3)[np.newaxis], r"coupled point 0 \(deck point 2\): not a rotation matrix: R\^T R "
                                   r"differs from the identity by 0\.0201 \(tolerance 1e-06\)"),
    (-np.eye(3)[np.newaxis], r"coupled point 0 \(deck point 2\): not a rotation matrix: its "
                             r"determinant is -1, not \+1 \(a reflection\)"),
    ([[["a", "b", "c"]] * 3], r"expected an array of numbers"),
])
def test_bad_orientations_raise_input_errors(riser, bad, message):
    sim = held(riser, steps=0)
    module = moorsim.Module(riser, TOP, coupling_step=DT)
    before = np.array(sim.state_vector)
    calls = {
        "Simulation()": lambda: moorsim.Simulation(riser, TOP, orientations=bad),
        "Simulation.step": lambda: sim.step(DT, TOP, REST, orientations=bad),
        "Simulation.orientations": lambda: setattr(sim, "orientations", bad),
        "Module()": lambda: moorsim.Module(riser, TOP, orientations=bad),
        "Module.calc_output": lambda: module.calc_output(0.0, TOP, orientations=bad),
        "Module.update_states": lambda: module.update_states(0.0, [0.0, DT], [TOP, TOP],
                                                             orientations=[bad, bad]),
        "Module.linearize": lambda: module.linearize(0.0, TOP, orientations=bad),
    }
    for name, call in calls.items():
        with pytest.raises(moorsim.InputError, match="^orientations: " + message) as e:
            call()
        assert e.value is not None, name
    with pytest.raises(moorsim.InputError, match=r"^orientations\[1\]: |^orientations: expected"):
        riser.simulate([0.0, DT], [TOP, TOP], orientations=[np.eye(3)[np.newaxis], bad])
    np.testing.assert_array_equal(sim.state_vector, before)
    np.testing.assert_array_equal(sim.orientations, np.eye(3)[np.newaxis])
    with pytest.raises(moorsim.InputError, match="expected one entry per input time"):
        module.update_states(0.0, [0.0, DT], [TOP, TOP], orientations=[np.eye(3)[np.newaxis]])
    # Within the tolerance (a rotation rounded to single precision) is accepted.
    sim.orientations = rotation(0.3, [1, 2, 3]).astype(np.float32)[np.newaxis]

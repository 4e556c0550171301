"""The lumped-mass model in time: System.simulate(), Simulation step by step, the module interface,
and the OC3 example.
"""

import io
import math
import re
import subprocess
import sys

import numpy as np
import pytest

import moorsim
from conftest import OC3_MOORDYN_DECK, SOURCE_DIR

DT = 0.01


def surge_motion(system, times, amplitude=5.0, period=20.0):
    """Positions (n, 3 num_coupled) of the coupled points under x = A sin(2 pi t / T)."""
    return np.array(
        [system.coupled_positions([amplitude * math.sin(2 * math.pi * t / period), 0, 0, 0, 0, 0]).ravel()
         for t in times]
    )


@pytest.fixture(scope="module")
def two_seconds(oc3_lines):
    times = np.arange(0.0, 2.0 + DT / 2, DT)
    positions = surge_motion(oc3_lines, times)
    return times, positions, oc3_lines.simulate(times, positions)


def test_simulate_shapes_and_values(oc3_lines, two_seconds):
    times, _, out = two_seconds
    n = len(times)
    assert n == 201
    np.testing.assert_array_equal(out.time, times)
    assert out.names == oc3_lines.output_channels == [
        "FAIRTEN1", "ANCHTEN1", "FAIRTEN2", "ANCHTEN2", "FAIRTEN3", "ANCHTEN3"]
    assert out.units == ["(N)"] * 6
    assert set(out.channels) == set(out.names)
    for name, series in out.channels.items():
        assert series.shape == (n,), name
        assert np.all(np.isfinite(series)), name
        assert np.all(series > 0), name
    assert out.values.shape == (n, 6)
    assert out.relaxation["relaxed"] and out.relaxation["converged"]
    assert out.mooring_time_step == pytest.approx(0.002)
    # A surge toward +x, where line 1's anchor lies, slackens line 1 and stretches lines 2 and 3.
    assert out["FAIRTEN1"][-1] < out["FAIRTEN1"][0]
    assert out["fairten2"][-1] > out["FAIRTEN2"][0]
    assert "FairTen3" in out and "FAIRTEN9" not in out
    with pytest.raises(KeyError):
        out["FAIRTEN9"]


def test_finite_difference_velocities_match_numpy_gradient(two_seconds):
    times, positions, _ = two_seconds
    uneven = np.concatenate([times[:50], times[50:] + 0.003 * np.sin(times[50:])])
    for t in (times, uneven):
        v = moorsim.finite_difference_velocities(t, positions)
        np.testing.assert_allclose(v, np.gradient(positions, t, axis=0), rtol=1e-12, atol=1e-12)
    v3 = moorsim.finite_difference_velocities(times, positions.reshape(len(times), 3, 3))
    assert v3.shape == (len(times), 3, 3)


def test_build_up_ramp(oc3_lines):
    r = np.linspace(-0.5, 1.5, 41)
    clamped = np.clip(r, 0.0, 1.0)
    np.testing.assert_allclose(moorsim.build_up_ramp(r), clamped**3 * (6 * clamped**2 - 15 * clamped + 10),
                               rtol=1e-14, atol=1e-15)
    assert moorsim.build_up_ramp(0.5) == pytest.approx(0.5)
    assert moorsim.build_up_ramp(np.zeros((2, 3))).shape == (2, 3)
    # A surge of 2 sin(2 pi t / 4) m from t = -4 s starts at full velocity (3.1 m/s); ramped over that lead-in it
    # starts from the deck positions at rest: the first rows keep the static tension.
    times = np.arange(-4.0, -3.5 + DT / 2, DT)
    positions = surge_motion(oc3_lines, times, amplitude=2.0, period=4.0)
    p0 = oc3_lines.coupled_positions().ravel()
    ramped = p0 + moorsim.build_up_ramp((times - times[0]) / 4.0)[:, None] * (positions - p0)
    plain, smooth = oc3_lines.simulate(times, positions), oc3_lines.simulate(times, ramped)
    static = smooth["FAIRTEN1"][0]
    assert abs(smooth["FAIRTEN1"][1] - static) < 1e-5 * static
    assert abs(plain["FAIRTEN1"][1] - static) > 0.1 * static


def test_with_dynamics_replaces_the_decks_options(oc3_lines):
    quick = oc3_lines.with_dynamics(dtM=0.001, TmaxIC=0.0)
    assert quick.dynamics["time_step"] == 0.001 and quick.dynamics["ic_max_time"] == 0.0
    assert oc3_lines.dynamics["time_step"] == pytest.approx(0.002), "the original is unchanged"
    assert not moorsim.Simulation(quick).relaxation["relaxed"]
    assert moorsim.Simulation(quick).mooring_time_step(0.01) == pytest.approx(0.001)
    assert oc3_lines.with_dynamics(dtM=0).dynamics["auto_time_step"]
    short = oc3_lines.with_dynamics(TmaxIC=2.0, dtIC=0.5, CdScaleIC=2.0, threshIC=1e-9)
    relaxation = moorsim.Simulation(short).relaxation
    assert relaxation["relaxed"] and relaxation["simulated_time"] <= 2.0 + 1e-9
    for bad in ({"dtM": -1.0}, {"TmaxIC": float("nan")}, {"threshIC": 0.0}, {"dtIC": float("inf")}):
        with pytest.raises(moorsim.InputError, match=next(iter(bad))):
            oc3_lines.with_dynamics(**bad)
    with pytest.raises(TypeError):
        oc3_lines.with_dynamics(dtOut=1.0)


def test_relaxation_takes_the_steps_of_the_coupling_step(oc3_lines):
    # moorsim issue 16 (3): dtM 6.5 ms is above OC3's stable step (6.45 ms); 10 ms coupling steps reduce it to
    # 5 ms, and the relaxation steps as they do. Relaxing with the deck's dtM as given diverges.
    big = oc3_lines.with_dynamics(dtM=0.0065, TmaxIC=5.0)
    sim = moorsim.Simulation(big, dt=DT)
    assert sim.relaxation["relaxed"] and sim.mooring_time_step(DT) == pytest.approx(0.005)
    for _ in range(10):
        sim.step(DT, big.coupled_positions([0, 0, 0, 0, 0, 0]))
    assert np.all(np.isfinite(sim.fairlead_tensions()))
    times = np.arange(0.0, 0.1 + DT / 2, DT)
    out = big.simulate(times, surge_motion(big, times, amplitude=0.0))
    assert out.relaxation["relaxed"] and np.all(np.isfinite(out.values))
    with pytest.raises(moorsim.SolverError):
        moorsim.Simulation(big)  # dt None: the deck's dtM, as stepping by 6.5 ms would take
    with pytest.raises(moorsim.InputError, match="coupling step"):
        moorsim.Simulation(big, dt=-1.0)


def test_step_by_step_equals_simulate(oc3_lines, two_seconds):
    times, positions, out = two_seconds
    velocities = moorsim.finite_difference_velocities(times, positions)
    sim = moorsim.Simulation(oc3_lines, positions[0], velocities[0])
    assert sim.relaxation == out.relaxation
    rows = [sim.channels()]
    for k in range(1, len(times)):
        forces = sim.step(times[k] - times[k - 1], positions[k], velocities[k])
        assert forces.shape == (3, 3)
        rows.append(sim.channels())
    for name in out.names:
        np.testing.assert_array_equal([r[name] for r in rows], out[name], err_msg=name)
    np.testing.assert_array_equal(sim.fairlead_tensions(), out.values[-1, [0, 2, 4]])
    assert sim.time == pytest.approx(times[-1])
    # Explicit velocities equal to the default finite differences give the same run.
    again = oc3_lines.simulate(times, positions.reshape(len(times), 3, 3), velocities)
    np.testing.assert_array_equal(again.values, out.values)


def test_simulation_state_access(oc3_lines):
    sim = moorsim.Simulation(oc3_lines, relax=False)
    assert not sim.relaxation["relaxed"]
    assert sim.node_positions(0).shape == (21, 3)
    assert sim.segment_tensions(1).shape == (20,)
    assert sim.point_positions.shape == (6, 3)
    np.testing.assert_array_equal(sim.coupled_positions, oc3_lines.coupled_positions())
    np.testing.assert_array_equal(sim.node_positions(0)[-1], oc3_lines.coupled_positions()[0])
    np.testing.assert_allclose(
        np.linalg.norm(sim.coupled_forces(), axis=1), sim.fairlead_tensions(), rtol=1e-12)
    assert sim.state_vector.shape == (3 * 2 * 3 * 19,)
    step, term = sim.stable_time_step()
    assert step > 0.002 and "line" in term
    assert sim.mooring_time_step(0.01) == pytest.approx(0.002)
    with pytest.raises(IndexError):
        sim.node_positions(3)


def test_module_interface_matches_simulation(oc3_lines):
    r0 = oc3_lines.coupled_positions()
    w = 2 * math.pi / 20

    def u(t):
        p, v = r0.copy(), np.zeros_like(r0)
        p[:, 0] += 5 * math.sin(w * t)
        v[:, 0] = 5 * w * math.cos(w * t)
        return p, v

    module = moorsim.Module(oc3_lines, *u(0.0), coupling_step=DT)
    sim = moorsim.Simulation(oc3_lines, *u(0.0))
    assert module.relaxation == sim.relaxation
    np.testing.assert_array_equal(module.states, sim.state_vector)
    for k in range(1, 101):
        t = (k - 1) * DT
        module.update_states(t, [t, t + DT], [u(t)[0], u(k * DT)[0]], [u(t)[1], u(k * DT)[1]])
        sim.step(DT, *u(k * DT))
    np.testing.assert_array_equal(module.states, sim.state_vector)
    y = module.calc_output(1.0, *u(1.0))
    np.testing.assert_array_equal(y.coupled_forces, sim.coupled_forces())
    np.testing.assert_array_equal(y.channel_values[[0, 2, 4]], sim.fairlead_tensions())
    assert y.channel_names == oc3_lines.output_channels
    assert len(y.node_positions) == 3 and y.node_positions[2].shape == (21, 3)
    np.testing.assert_array_equal(module.inputs[0], u(1.0)[0])


def test_module_calc_output_leaves_states_alone(oc3_lines):
    module = moorsim.Module(oc3_lines, relax=False, channels=["FairTen1"])
    before = module.states
    r0 = oc3_lines.coupled_positions()
    first = module.calc_output(0.0, r0)
    module.calc_output(0.0, r0 + [3.0, 0.0, 0.0])
    np.testing.assert_array_equal(module.states, before)
    np.testing.assert_array_equal(module.calc_output(0.0, r0).channel_values, first.channel_values)
    assert first.channels == {"FAIRTEN1": first.channel_values[0]}
    dxdt = module.state_derivative(0.0, r0)
    assert dxdt.shape == before.shape and np.all(np.isfinite(dxdt))
    with pytest.raises(moorsim.InputError, match="FAIRTEN7"):
        moorsim.Module(oc3_lines, relax=False, channels=["FAIRTEN7"])


def test_module_checkpoint_round_trip(oc3_lines, tmp_path):
    r0 = oc3_lines.coupled_positions()
    module = moorsim.Module(oc3_lines, coupling_step=DT)

    def run(start, steps):
        for k in range(start, start + steps):
            t = k * DT
            p0 = r0 + [0.1 * t, 0, 0]
            p1 = r0 + [0.1 * (t + DT), 0, 0]
            module.update_states(t, [t, t + DT], [p0, p1], [[[0.1, 0, 0]] * 3] * 2)
        return module.states

    run(0, 20)
    saved = module.save_checkpoint(20 * DT)
    info = moorsim.Module.checkpoint_info(saved)
    assert info["time"] == pytest.approx(0.2) and info["state_size"] == module.states.size
    assert info["model_identity"] == module.model_identity
    module.save_checkpoint_file(tmp_path / "run.chk", 20 * DT)
    first = run(20, 20)
    assert module.restore_checkpoint(saved) == pytest.approx(0.2)
    np.testing.assert_array_equal(run(20, 20), first)
    assert module.restore_checkpoint_file(tmp_path / "run.chk") == pytest.approx(0.2)
    np.testing.assert_array_equal(run(20, 20), first)
    with pytest.raises(moorsim.InputError):
        module.restore_checkpoint(saved[:-1] + bytes([saved[-1] ^ 1]))
    # The same lines with automatic steps are another model, and the refusal names the setting.
    automatic = moorsim.Module(oc3_lines.with_dynamics(dtM=0), coupling_step=DT, relax=False)
    with pytest.raises(
        moorsim.InputError,
        match=r"another model: options\.auto_time_step is off in the checkpoint, on in this model",
    ):
        automatic.restore_checkpoint(saved)
    module.end()
    with pytest.raises(moorsim.Error, match="ended"):
        module.states


def test_module_linearization(oc3_lines):
    module = moorsim.Module(oc3_lines, relax=False)
    r0 = oc3_lines.coupled_positions()
    lin = module.linearize(0.0, r0)
    nx, nu = module.states.size, 18
    ny = 18 + 2 * 3 * 21 * 3 + len(module.channel_names)
    assert lin.dXdx.shape == (nx, nx) and lin.dXdu.shape == (nx, nu)
    assert lin.dYdx.shape == (ny, nx) and lin.dYdu.shape == (ny, nu)
    assert len(lin.x_names) == nx and len(lin.u_names) == nu and len(lin.y_names) == ny
    assert np.all(np.isfinite(lin.dXdx))


def test_oc3_example_prints_the_module_run(oc3_lines):
    """examples/python/oc3.py prints FAIRTEN<id> %.17g at t = 10 s; the same run through Simulation
    gives the same numbers (to 1e-12 relative, the tolerance between the languages' examples)."""
    script = SOURCE_DIR / "examples" / "python" / "oc3.py"
    proc = subprocess.run([sys.executable, str(script), str(OC3_MOORDYN_DECK)],
                          capture_output=True, text=True, timeout=600, check=True)
    printed = {}
    for line in proc.stdout.splitlines():
        name, value = line.split()
        assert re.fullmatch(r"FAIRTEN\d+", name)
        printed[name] = float(value)
        assert float(value) == float("%.17g" % float(value))
    assert list(printed) == ["FAIRTEN1", "FAIRTEN2", "FAIRTEN3"]

    r0 = oc3_lines.coupled_positions()
    w = 2 * math.pi / 20

    def u(t):
        p, v = r0.copy(), np.zeros_like(r0)
        p[:, 0] += 5 * math.sin(w * t)
        v[:, 0] = 5 * w * math.cos(w * t)
        return p, v

    sim = moorsim.Simulation(oc3_lines, *u(0.0))
    for k in range(1, 1001):
        sim.step(DT, *u(k * DT))
    np.testing.assert_allclose(list(printed.values()), sim.fairlead_tensions(), rtol=1e-12, atol=0)


# --- progress ---------------------------------------------------------------------------------------------------------


def test_simulate_reports_progress(oc3_lines, capsys):
    times = np.arange(0.0, 0.5 + DT / 2, DT)
    positions = surge_motion(oc3_lines, times)
    calls = []
    out = oc3_lines.simulate(times, positions, relax=False, progress=calls.append)
    # The start, the first step (where the estimate of the time left starts), at most ten a second, the end.
    assert calls[:2] == [0.0, pytest.approx(1 / (len(times) - 1))] and calls[-1] == 1.0, calls
    assert calls == sorted(calls) and len(calls) <= len(times)
    quiet = oc3_lines.simulate(times, positions, relax=False, progress=False)
    np.testing.assert_array_equal(out.values, quiet.values)
    assert capsys.readouterr().err == ""
    oc3_lines.simulate(times, positions, relax=False)  # None: stderr is not a terminal here
    assert capsys.readouterr().err == ""
    oc3_lines.simulate(times, positions, relax=False, progress=True)
    err = capsys.readouterr().err
    assert err.startswith("\rsimulate [") and "100%" in err and err.endswith("\n") and err.count("\n") == 1, repr(err)


def test_simulate_progress_errors(oc3_lines, capsys):
    times = np.arange(0.0, 0.2 + DT / 2, DT)
    positions = surge_motion(oc3_lines, times)

    def stop(fraction):
        if fraction > 0.5:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        oc3_lines.simulate(times, positions, relax=False, progress=stop)
    with pytest.raises(TypeError, match="progress"):
        oc3_lines.simulate(times, positions, relax=False, progress="yes")


def test_progress_bar_estimates_the_time_left():
    # A clock read at construction and at every call: 0 (start), then 0, 1, 3, 3.05, 4 s.
    ticks = iter([0.0, 0.0, 1.0, 3.0, 3.05, 4.0])
    stream = io.StringIO()
    bar = moorsim.progress.ProgressBar("sweep", stream, clock=lambda: next(ticks))
    for fraction in (0.0, 0.25, 0.5, 0.55, 1.0):
        bar(fraction)
    frames = stream.getvalue().split("\r")[1:]
    # The rate since the first fraction above 0 (0.25 at 1 s): 0.25 in 2 s, so 0.5 left takes 4 s. The call at 3.05 s
    # comes within 0.1 s of the last drawing and is not drawn; the end is, without an estimate, and ends the line.
    assert frames == [
        "sweep [------------------------------]   0%  0.0 s",
        "sweep [#######-----------------------]  25%  1.0 s",
        "sweep [###############---------------]  50%  3.0 s, 4.0 s left",
        "sweep [##############################] 100%  4.0 s" + " " * len(", 4.0 s left") + "\n",
    ], frames
    assert moorsim.progress.duration_text(185) == "3 min 05 s"

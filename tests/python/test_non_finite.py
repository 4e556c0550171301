"""NaN and infinities through the Python API raise moorsim.InputError naming the argument, before any solve
(docs/reliability.md, "Non-finite inputs")."""

import math

import numpy as np
import pytest

import moorsim

BAD = [math.nan, math.inf, -math.inf]


@pytest.mark.parametrize("bad", BAD, ids=["nan", "inf", "-inf"])
def test_statics_offset(oc3, bad):
    for k in range(6):
        offset = [0.0] * 6
        offset[k] = bad
        with pytest.raises(moorsim.InputError, match=rf"offset\[{k}\]"):
            oc3.statics(offset)
        with pytest.raises(moorsim.InputError, match=rf"offset\[{k}\]"):
            oc3.stiffness(offset)


@pytest.mark.parametrize("bad", BAD, ids=["nan", "inf", "-inf"])
def test_simulation_step(oc3_lines, bad):
    sim = moorsim.Simulation(oc3_lines, relax=False)
    p = oc3_lines.coupled_positions()
    bad_p = np.array(p, dtype=float)
    bad_p.flat[4] = bad
    with pytest.raises(moorsim.InputError, match="finite"):
        sim.step(0.01, bad_p)
    with pytest.raises(moorsim.InputError, match="finite"):
        sim.step(0.01, p, velocities=bad_p)
    with pytest.raises(moorsim.InputError, match="dt"):
        sim.step(bad, p)
    # Nothing was taken in: the simulation still steps.
    sim.step(0.01, p)


@pytest.mark.parametrize("bad", BAD, ids=["nan", "inf", "-inf"])
def test_simulate_times(oc3_lines, bad):
    t = np.array([0.0, 0.1, 0.2])
    p = np.tile(oc3_lines.coupled_positions().ravel(), (3, 1))
    bad_t = t.copy()
    bad_t[1] = bad
    with pytest.raises(moorsim.InputError, match="finite|increase"):
        oc3_lines.simulate(bad_t, p, relax=False)


@pytest.mark.parametrize("bad", BAD, ids=["nan", "inf", "-inf"])
def test_module_inputs(oc3_lines, bad):
    module = moorsim.Module(oc3_lines, relax=False)
    p = oc3_lines.coupled_positions()
    bad_p = np.array(p, dtype=float)
    bad_p.flat[2] = bad
    with pytest.raises(moorsim.InputError, match="finite"):
        module.calc_output(0.0, bad_p)
    with pytest.raises(moorsim.InputError, match="finite"):
        module.calc_output(bad, p)
    with pytest.raises(moorsim.InputError, match="finite"):
        module.update_states(0.0, [0.0, 0.01], [p, bad_p])
    with pytest.raises(moorsim.InputError, match="finite"):
        module.update_states(0.0, [0.0, bad], [p, p])
    loads = [np.zeros((21, 3)) for _ in range(oc3_lines.num_lines)]  # 20 segments per line
    loads[1][5, 0] = bad
    with pytest.raises(moorsim.InputError, match="finite"):
        module.calc_output(0.0, p, node_loads=loads)

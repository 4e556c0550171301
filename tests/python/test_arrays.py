"""NumPy arrays: results are views of the C++ storage without copies where it is contiguous and owned
by a Python object (read-only, the owner kept alive by the view), new arrays otherwise.
"""

import gc

import numpy as np

import moorsim


def is_view(a):
    return not a.flags.owndata and a.base is not None and not a.flags.writeable


def test_statics_result_arrays_are_views(oc3):
    res = oc3.statics([5, 0, 0, 0, 0, 0])
    for name in ("fairlead_tension", "anchor_tension", "horizontal_tension", "vertical_force",
                 "seabed_length", "fairlead_force", "anchor_force", "fairlead_position",
                 "anchor_position", "point_positions", "point_forces", "vessel_load", "offset"):
        a = getattr(res, name)
        assert a.dtype == np.float64, name
        assert is_view(a), name
        # Two reads see the same memory: no copy was made.
        assert np.shares_memory(a, getattr(res, name)), name
    assert res.fairlead_force.flags.c_contiguous


def test_views_keep_their_owner_alive(oc3):
    tension = oc3.statics().fairlead_tension  # the result itself is dropped at once
    gc.collect()
    np.testing.assert_allclose(tension, 911089.456952, rtol=1e-6)


def test_computed_arrays_are_new(oc3):
    res = oc3.statics()
    for a in (oc3.stiffness(), res.line_profile(0), oc3.coupled_positions(), oc3.point_positions,
              oc3.line_ids):
        assert a.flags.owndata and a.flags.writeable


def test_simulation_output_channels_view_the_table(oc3_lines):
    times = np.linspace(0.0, 0.2, 21)
    positions = np.tile(oc3_lines.coupled_positions().ravel(), (21, 1))
    out = oc3_lines.simulate(times, positions, relax=False)
    values = out.values
    assert is_view(values) and values.flags.f_contiguous
    for c, name in enumerate(out.names):
        series = out.channels[name]
        assert is_view(series) and series.flags.c_contiguous
        assert np.shares_memory(series, values)
        np.testing.assert_array_equal(series, values[:, c])
    assert is_view(out.time)


def test_simulation_views_are_live(oc3_lines):
    sim = moorsim.Simulation(oc3_lines, relax=False)
    nodes = sim.node_positions(0)
    snapshot = np.array(nodes)
    assert is_view(nodes) and np.shares_memory(nodes, sim.node_positions(0))
    assert is_view(sim.state_vector) and is_view(sim.segment_tensions(0))
    forces = sim.step(0.01, oc3_lines.coupled_positions() + [0.05, 0.0, 0.0])
    assert forces.flags.owndata  # step() returns a new array
    assert not np.array_equal(nodes, snapshot)  # the view follows the state
    np.testing.assert_array_equal(nodes, sim.node_positions(0))


def test_equilibrium_and_module_outputs_are_views(oc3_lines):
    eq = oc3_lines.equilibrium()
    assert all(is_view(r) for r in eq.node_positions)
    assert is_view(eq.fairlead_tension)
    module = moorsim.Module(oc3_lines, relax=False)
    y = module.calc_output(0.0, oc3_lines.coupled_positions())
    assert is_view(y.coupled_forces) and is_view(y.channel_values)
    assert module.states.flags.owndata  # states are copied in and out

"""moorsim.plot draws into PNG files (matplotlib's Agg backend)."""

import matplotlib.pyplot as plt
import numpy as np
import pytest

import moorsim
import moorsim.plot

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def save(ax, path):
    ax.figure.savefig(path, dpi=60)
    plt.close(ax.figure)
    data = path.read_bytes()
    assert data.startswith(PNG_MAGIC) and len(data) > 2000


def test_lines_3d_from_system_and_result(oc3, tmp_path):
    save(moorsim.plot.plot_lines_3d(oc3), tmp_path / "system.png")
    save(moorsim.plot.plot_lines_3d(oc3.statics([10, 0, 0, 0, 0, 0]), linewidth=2), tmp_path / "res.png")
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    assert moorsim.plot.plot_lines_3d(oc3, ax=ax, offset=[0, 0, 0, 0, 0, 30]) is ax
    save(ax, tmp_path / "given_axes.png")


@pytest.mark.parametrize("plane", ["xz", "yz", "xy"])
def test_lines_2d(oc3, tmp_path, plane):
    save(moorsim.plot.plot_lines_2d(oc3.statics(), plane=plane), tmp_path / f"{plane}.png")


def test_lumped_mass_shapes(oc3_lines, tmp_path):
    save(moorsim.plot.plot_lines_3d(oc3_lines.equilibrium()), tmp_path / "equilibrium.png")
    sim = moorsim.Simulation(oc3_lines, relax=False)
    save(moorsim.plot.plot_lines_2d(sim), tmp_path / "simulation.png")
    module = moorsim.Module(oc3_lines, relax=False)
    y = module.calc_output(0.0, oc3_lines.coupled_positions())
    lines, system = moorsim.plot.line_coordinates(y)
    assert system is None and len(lines) == 3 and lines[0].shape == (21, 3)
    save(moorsim.plot.plot_lines_2d(y, plane="xy"), tmp_path / "module.png")


def test_tensions(oc3_lines, tmp_path):
    times = np.linspace(0.0, 0.5, 51)
    positions = np.array([oc3_lines.coupled_positions([t, 0, 0, 0, 0, 0]).ravel() for t in times])
    out = oc3_lines.simulate(times, positions, relax=False)
    ax = moorsim.plot.plot_tensions(out)
    assert len(ax.get_lines()) == 6 and ax.get_ylabel() == "force (kN)"
    save(ax, tmp_path / "tensions.png")
    ax = moorsim.plot.plot_tensions(out, channels="FairTen1", scale=1.0)
    assert len(ax.get_lines()) == 1 and ax.get_ylabel() == "force (N)"
    save(ax, tmp_path / "one.png")
    with pytest.raises(KeyError):
        moorsim.plot.plot_tensions(out, channels=["NOPE"])


def test_bad_arguments(oc3):
    with pytest.raises(moorsim.InputError, match="plane"):
        moorsim.plot.plot_lines_2d(oc3, plane="zz")
    with pytest.raises(TypeError):
        moorsim.plot.plot_lines_3d("not a system")
    with pytest.raises(TypeError):
        moorsim.plot.plot_tensions(oc3)

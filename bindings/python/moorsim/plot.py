"""Drawings of mooring systems with matplotlib: the lines in 3D and in a vertical or horizontal plane,
and tension time series.

Every function draws into the Axes it is given (``ax``) or into a new figure, and returns the Axes,
so that the caller decides what to do with it (``ax.figure.savefig("lines.png")``). Nothing is shown
or saved here. For files without a display, select a non-interactive backend before importing
pyplot (``matplotlib.use("Agg")`` or ``MPLBACKEND=Agg``).

What can be drawn (``obj`` below):

- a :class:`moorsim.System`: its quasi-static solution at ``offset`` (solved here),
- a :class:`moorsim.StaticsResult`: the catenary profiles, sampled at ``samples`` points per line,
- a :class:`moorsim.EquilibriumResult`, :class:`moorsim.Simulation` or
  :class:`moorsim.ModuleOutputs`: the lumped-mass nodes (straight segments between them).
"""

import numpy as np

from . import _moorsim
from .errors import InputError

__all__ = ["line_coordinates", "plot_lines_3d", "plot_lines_2d", "plot_tensions"]

_PLANES = {"xz": (0, 2), "yz": (1, 2), "xy": (0, 1)}
_AXIS_LABELS = ("x (m)", "y (m)", "z (m)")


def line_coordinates(obj, samples=50, offset=None):
    """The world coordinates of every line of ``obj`` (see the module docstring).

    Args:
        obj: a System, StaticsResult, EquilibriumResult, Simulation or ModuleOutputs.
        samples: points per line for catenary profiles (System, StaticsResult).
        offset: vessel offset for a System (6 values, angles in degrees); None: zero.

    Returns:
        (lines, system): a list with one (n, 3) array per line (m), and the System they belong
        to (None for ModuleOutputs, which does not know it).

    Raises:
        TypeError: ``obj`` is none of the above.
        moorsim.Error: the statics of a System failed.
    """
    if isinstance(obj, _moorsim.System):
        obj = obj.statics(offset)
    if isinstance(obj, _moorsim.StaticsResult):
        lines = [obj.line_profile(k, samples) for k in range(len(obj.fairlead_tension))]
        return lines, obj.system
    if isinstance(obj, _moorsim.EquilibriumResult):
        return [np.array(r) for r in obj.node_positions], obj.system
    if isinstance(obj, _moorsim.Simulation):
        return [np.array(obj.node_positions(k)) for k in range(obj.system.num_lines)], obj.system
    if isinstance(obj, _moorsim.ModuleOutputs):
        return [np.array(r) for r in obj.node_positions], None
    raise TypeError(
        "expected a moorsim System, StaticsResult, EquilibriumResult, Simulation or "
        f"ModuleOutputs, got {type(obj).__name__}"
    )


def _labels(system, count):
    if system is None:
        return [f"line {k + 1}" for k in range(count)]
    return [f"line {i}" for i in system.line_ids]


def _new_axes(projection=None):
    import matplotlib.pyplot as plt

    fig = plt.figure()
    return fig.add_subplot(projection=projection) if projection else fig.add_subplot()


def plot_lines_3d(obj, ax=None, samples=50, offset=None, seabed=True, **line_kwargs):
    """Draws the lines in 3D.

    Args:
        obj: what to draw (see the module docstring).
        ax: a matplotlib 3D Axes (``projection="3d"``); None: a new figure.
        samples: points per line for catenary profiles.
        offset: vessel offset when ``obj`` is a System (6 values, angles in degrees).
        seabed: outline the seabed (z = -depth) under the lines when the depth is known.
        **line_kwargs: passed to ``Axes.plot`` for every line (e.g. ``linewidth=2``).

    Returns:
        The Axes drawn into.
    """
    lines, system = line_coordinates(obj, samples, offset)
    if ax is None:
        ax = _new_axes("3d")
    for xyz, label in zip(lines, _labels(system, len(lines))):
        ax.plot(xyz[:, 0], xyz[:, 1], xyz[:, 2], label=label, **line_kwargs)
        ax.scatter(*xyz[0], marker="v", color="k", s=12)  # end A (anchor end)
        ax.scatter(*xyz[-1], marker="o", color="k", s=12)  # end B (fairlead end)
    every = np.vstack(lines) if lines else np.zeros((1, 3))
    low, high = every.min(axis=0), every.max(axis=0)
    if seabed and system is not None and system.depth > 0:
        z = -system.depth
        xs = [low[0], high[0], high[0], low[0], low[0]]
        ys = [low[1], low[1], high[1], high[1], low[1]]
        ax.plot(xs, ys, [z] * 5, color="0.5", linewidth=0.8, linestyle="--")
        low[2] = min(low[2], z)
    # Equal scales horizontally; the vertical is stretched to at least a third of the box when the
    # system is much wider than deep, so that the catenaries stay visible.
    span = np.maximum(high - low, 1e-9)
    aspect = span / span[:2].max()
    aspect[2] = min(max(aspect[2], 1.0 / 3.0), 1.0)
    ax.set_box_aspect(tuple(aspect))
    ax.set_xlabel(_AXIS_LABELS[0])
    ax.set_ylabel(_AXIS_LABELS[1])
    ax.set_zlabel(_AXIS_LABELS[2])
    ax.legend(loc="upper left", fontsize="small")
    return ax


def plot_lines_2d(obj, ax=None, plane="xz", samples=50, offset=None, seabed=True, **line_kwargs):
    """Draws the lines projected on a plane.

    Args:
        obj: what to draw (see the module docstring).
        ax: a matplotlib Axes; None: a new figure.
        plane: "xz" (side view), "yz" (front view) or "xy" (plan view).
        samples: points per line for catenary profiles.
        offset: vessel offset when ``obj`` is a System (6 values, angles in degrees).
        seabed: draw the seabed (z = -depth) in the vertical planes when the depth is known, and
            the still-water surface z = 0.
        **line_kwargs: passed to ``Axes.plot`` for every line.

    Returns:
        The Axes drawn into.

    Raises:
        moorsim.InputError: an unknown plane.
    """
    if plane not in _PLANES:
        raise InputError(f"plane: expected one of {sorted(_PLANES)}, got {plane!r}")
    i, j = _PLANES[plane]
    lines, system = line_coordinates(obj, samples, offset)
    if ax is None:
        ax = _new_axes()
    for xyz, label in zip(lines, _labels(system, len(lines))):
        ax.plot(xyz[:, i], xyz[:, j], label=label, **line_kwargs)
        ax.plot(xyz[0, i], xyz[0, j], "kv", markersize=4)
        ax.plot(xyz[-1, i], xyz[-1, j], "ko", markersize=4)
    if seabed and j == 2:
        ax.axhline(0.0, color="tab:blue", linewidth=0.8, linestyle=":")
        if system is not None and system.depth > 0:
            ax.axhline(-system.depth, color="0.4", linewidth=0.8, linestyle="--")
    ax.set_xlabel(_AXIS_LABELS[i])
    ax.set_ylabel(_AXIS_LABELS[j])
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, linewidth=0.3)
    ax.legend(fontsize="small")
    return ax


def plot_tensions(out, channels=None, ax=None, scale=1e-3, **line_kwargs):
    """Draws time series of a simulation's channels (by default its tensions).

    Args:
        out: a SimulationOutput (System.simulate()).
        channels: channel names to draw; None: those whose name contains "TEN" (FAIRTEN1,
            ANCHTEN1, ...), else every channel in N.
        ax: a matplotlib Axes; None: a new figure.
        scale: factor on the values (default 1e-3: kN for forces in N; 1 leaves them as they
            are). The y label says which (forces in kN, MN or N when every channel drawn is in
            N).
        **line_kwargs: passed to ``Axes.plot`` for every channel.

    Returns:
        The Axes drawn into.

    Raises:
        KeyError: a channel the output does not have.
    """
    if not isinstance(out, _moorsim.SimulationOutput):
        raise TypeError(f"expected a moorsim SimulationOutput, got {type(out).__name__}")
    if channels is None:
        channels = [n for n in out.names if "TEN" in n]
        if not channels:
            channels = [n for n, u in zip(out.names, out.units) if u == "(N)"]
    elif isinstance(channels, str):
        channels = [channels]
    if ax is None:
        ax = _new_axes()
    for name in channels:
        ax.plot(out.time, np.asarray(out[name]) * scale, label=name, **line_kwargs)
    ax.set_xlabel("time (s)")
    units = {out.unit(name) for name in channels}
    if units == {"(N)"}:
        ax.set_ylabel({1e-3: "force (kN)", 1e-6: "force (MN)", 1.0: "force (N)"}.get(
            scale, f"force (N) x {scale:g}"))
    else:
        ax.set_ylabel("value" if scale == 1.0 else f"value x {scale:g}")
    ax.grid(True, linewidth=0.3)
    if channels:
        ax.legend(fontsize="small")
    return ax

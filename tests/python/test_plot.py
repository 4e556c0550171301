"""moorsim.plot draws into PNG, GIF and MP4 files (matplotlib's Agg backend).

Every figure is rendered and checked for what a reader of a report needs: axis labels, a legend with each entry once,
limits that hold all the data, the file written.
"""

import math

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib import animation
from matplotlib.collections import LineCollection

import moorsim
import moorsim.plot

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
MIN_PNG_BYTES = 2000  # a blank 60-dpi figure is smaller
# The least fraction of an Axes' limits the data spans: what the 4% margins on each side of the longer span leave of
# the shorter one (OC3: 320 m of depth against 850 m of spread), well above the half that was empty before.
MIN_FILL = 0.75


def save(fig, path):
    fig.savefig(path, dpi=60)
    plt.close(fig)
    data = path.read_bytes()
    assert data.startswith(PNG_MAGIC) and len(data) > MIN_PNG_BYTES


def legend_labels(ax):
    legend = ax.get_legend()
    assert legend is not None, "no legend"
    labels = [t.get_text() for t in legend.get_texts()]
    assert len(labels) == len(set(labels)), f"legend entries repeat: {labels}"
    return labels


def drawn_points(ax):
    """Every data point of the lines and line collections of a 2-D Axes, (n, 2); NaN for an x that is not in data
    units (axhline: the x span is the Axes')."""
    points = []
    for line in ax.get_lines():
        xy = np.column_stack([np.asarray(line.get_xdata(), dtype=float), np.asarray(line.get_ydata(), dtype=float)])
        if not len(xy):
            continue
        if line.get_transform() != ax.transData:
            xy[:, 0] = np.nan
        points.append(xy)
    for coll in ax.collections:
        if isinstance(coll, LineCollection):
            points += [np.asarray(seg, dtype=float) for seg in coll.get_segments()]
    return np.vstack(points)


def check_axes_2d(ax):
    assert ax.get_xlabel() and ax.get_ylabel()
    pts = drawn_points(ax)
    (x0, x1), (y0, y1) = sorted(ax.get_xlim()), sorted(ax.get_ylim())
    x = pts[np.isfinite(pts[:, 0]), 0]
    assert np.all(x >= x0) and np.all(x <= x1), (x.min(), x.max(), x0, x1)
    assert np.all(pts[:, 1] >= y0) and np.all(pts[:, 1] <= y1), (pts[:, 1].min(), pts[:, 1].max(), y0, y1)
    return legend_labels(ax) if ax.get_legend() is not None else []


def fill_fraction(ax, lines):
    """The fraction of the x and y limits that the lines' data spans."""
    every = np.vstack(lines)
    (x0, x1), (y0, y1) = sorted(ax.get_xlim()), sorted(ax.get_ylim())
    return np.ptp(every[:, 0]) / (x1 - x0), np.ptp(every[:, 1]) / (y1 - y0)


# --- profiles, plan, projections --------------------------------------------------------------------------------------


def test_overlaid_states_with_labels(oc3, tmp_path):
    # plot_lines_2d(r, label=...) raised TypeError (label given twice) before; every state's lines now share its one
    # legend entry, and the markers, seabed and vessel appear once however many states are drawn.
    ax = moorsim.plot.plot_lines_2d(oc3.statics(), label="0 m")
    moorsim.plot.plot_lines_2d(oc3.statics([20, 0, 0, 0, 0, 0]), ax=ax, label="20 m")
    labels = check_axes_2d(ax)
    assert labels.count("0 m") == 1 and labels.count("20 m") == 1
    assert {"anchor", "fairlead", "seabed", "still water level"} <= set(labels)
    colors = {line.get_color() for line in ax.get_lines() if line.get_label() in ("0 m", "20 m")}
    assert len(colors) == 2, "one colour per state"
    save(ax.figure, tmp_path / "states.png")

    ax = moorsim.plot.plot_profiles(oc3.statics(), label="0 m")
    moorsim.plot.plot_profiles(oc3.statics([20, 0, 0, 0, 0, 0]), ax=ax, label="20 m")
    labels = check_axes_2d(ax)
    assert labels[:2] == ["0 m", "20 m"] and "vessel (fairlead ring)" in labels
    save(ax.figure, tmp_path / "profile_states.png")


def test_profiles_in_the_plane_of_each_line(oc3, tmp_path):
    res = oc3.statics([20, 0, 0, 0, 0, 0])
    ax = moorsim.plot.plot_profiles(res)
    labels = check_axes_2d(ax)
    assert [f"line {i}" for i in oc3.line_ids] == labels[:3]
    assert ax.get_xlabel() == "horizontal distance from the anchor (m)" and ax.get_ylabel() == "z (m)"
    drawn = {line.get_label(): np.column_stack(line.get_data()) for line in ax.get_lines()}
    for k, line_id in enumerate(oc3.line_ids):
        xyz = res.line_profile(k, 50)
        anchor, fairlead = xyz[0], xyz[-1]
        s, z = drawn[f"line {line_id}"].T
        assert s[0] == pytest.approx(0.0, abs=1e-9)  # from the anchor
        assert s[-1] == pytest.approx(math.hypot(*(fairlead[:2] - anchor[:2])), rel=1e-12)
        np.testing.assert_allclose(z, xyz[:, 2], rtol=0, atol=0)
    # Lines 2 and 3 are mirror images in the side plane of a surge: they lie on each other in the profile, so the
    # second is dashed; line 1 (slack, shorter span) stays solid.
    styles = [drawn_line.get_linestyle() for drawn_line in ax.get_lines()[:3]]
    assert styles[0] == "-" and styles[1] == "-" and styles[2] == "--", styles
    # The data (the lines and the water surface above them) fills the Axes: equal scales shrink the box rather than
    # widen the limits, which left half the picture empty.
    fx, fy = fill_fraction(ax, [drawn[f"line {i}"] for i in oc3.line_ids] + [np.array([[0.0, 0.0]])])
    assert fx > MIN_FILL and fy > MIN_FILL, (fx, fy)
    assert ax.get_aspect() == 1.0
    save(ax.figure, tmp_path / "profiles.png")


def test_side_view_lines_that_coincide_are_dashed(oc3, tmp_path):
    # The x-z side view of OC3 at rest: lines 2 and 3 (at +-120 degrees) project onto the same curve and the later
    # one hid the earlier.
    res = oc3.statics()
    ax = moorsim.plot.plot_lines_2d(res, plane="xz")
    styles = [line.get_linestyle() for line in ax.get_lines()[:3]]
    assert styles == ["-", "-", "--"], styles
    check_axes_2d(ax)
    fx, fy = fill_fraction(ax, [res.line_profile(k, 50)[:, [0, 2]] for k in range(3)] + [np.array([[0.0, 0.0]])])
    assert fx > MIN_FILL and fy > MIN_FILL, (fx, fy)
    save(ax.figure, tmp_path / "xz.png")


@pytest.mark.parametrize("plane", ["xz", "yz", "xy", "profile"])
def test_lines_2d_planes(oc3, tmp_path, plane):
    ax = moorsim.plot.plot_lines_2d(oc3.statics(), plane=plane)
    check_axes_2d(ax)
    save(ax.figure, tmp_path / f"{plane}.png")


def test_plan_view_draws_the_vessel(oc3, tmp_path):
    res = oc3.statics([20, 0, 0, 0, 0, 0])
    ax = moorsim.plot.plot_plan(res)
    labels = check_axes_2d(ax)
    assert "vessel (fairlead ring)" in labels
    vessel = [p for p in ax.patches if p.get_label() == "vessel (fairlead ring)"]
    assert len(vessel) == 1
    fairleads = np.asarray(res.point_positions)[np.array(oc3.point_kinds) == "vessel"]
    centre = fairleads[:, :2].mean(axis=0)
    np.testing.assert_allclose(vessel[0].center, centre, rtol=0, atol=1e-9)
    assert vessel[0].get_radius() == pytest.approx(np.max(np.linalg.norm(fairleads[:, :2] - centre, axis=1)))
    assert centre[0] == pytest.approx(20.0, abs=1e-9)  # the surge moves it
    save(ax.figure, tmp_path / "plan.png")


def test_tension_colouring_and_colour_bar(oc3, tmp_path):
    res = oc3.statics([20, 0, 0, 0, 0, 0])
    for draw in (moorsim.plot.plot_profiles, moorsim.plot.plot_plan):
        ax = draw(res, color_by="tension")
        check_axes_2d(ax)
        colored = [c for c in ax.collections if isinstance(c, LineCollection)]
        assert len(colored) == 3
        every = np.concatenate([res.line_profile_tension(k, 50) for k in range(3)]) / 1e3
        values = np.concatenate([c.get_array() for c in colored])
        assert every.min() <= values.min() and values.max() <= every.max()
        assert colored[0].norm.vmin == pytest.approx(every.min()) and colored[0].norm.vmax == pytest.approx(every.max())
        bars = [a for a in ax.figure.axes if a is not ax]
        assert len(bars) == 1 and bars[0].get_ylabel() == "effective tension (kN)"
        save(ax.figure, tmp_path / f"{draw.__name__}_tension.png")


def test_lumped_mass_shapes(oc3_lines, tmp_path):
    eq = oc3_lines.equilibrium()
    ax = moorsim.plot.plot_lines_3d(eq)
    save(ax.figure, tmp_path / "equilibrium.png")
    with pytest.raises(ValueError, match="no tensions"):
        moorsim.plot.plot_profiles(eq, color_by="tension")
    sim = moorsim.Simulation(oc3_lines, relax=False)
    ax = moorsim.plot.plot_profiles(sim, color_by="tension")
    check_axes_2d(ax)
    tensions = moorsim.plot.line_tensions(sim)
    assert tensions[0][0] == pytest.approx(np.linalg.norm(sim.node_forces(0)[0]))
    seg = sim.segment_tensions(0)
    assert tensions[0][1] == pytest.approx(0.5 * (seg[0] + seg[1]))
    save(ax.figure, tmp_path / "simulation.png")
    module = moorsim.Module(oc3_lines, relax=False)
    y = module.calc_output(0.0, oc3_lines.coupled_positions())
    lines, system = moorsim.plot.line_coordinates(y)
    assert system is None and len(lines) == 3 and lines[0].shape == (21, 3)
    ax = moorsim.plot.plot_lines_2d(y, plane="xy")
    check_axes_2d(ax)
    save(ax.figure, tmp_path / "module.png")


# --- 3-D --------------------------------------------------------------------------------------------------------------


def least_sine(ax, lines):
    """The least |sin| of the angle between the view direction and a line's horizontal direction."""
    view = math.radians(ax.azim)
    return min(abs(math.sin(view - math.atan2(*(xyz[-1, 1::-1] - xyz[0, 1::-1])))) for xyz in lines)


def label_inside_figure(ax, axis):
    fig = ax.figure
    fig.canvas.draw()
    box = axis.label.get_window_extent(fig.canvas.get_renderer())
    return box.x0 >= 0 and box.y0 >= 0 and box.x1 <= fig.bbox.width and box.y1 <= fig.bbox.height


def test_lines_3d_view_and_aspect(oc3, tmp_path):
    res = oc3.statics()
    lines = [res.line_profile(k, 50) for k in range(3)]
    ax = moorsim.plot.plot_lines_3d(res)
    # matplotlib's default azimuth (-60) looks along OC3's line 2, drawing it as a stub; the view chosen is half a
    # right angle at least from every line (for three lines 120 degrees apart the best is 30 degrees: sin = 0.5).
    assert least_sine(ax, lines) == pytest.approx(0.5, abs=0.01)
    ax.view_init(elev=ax.elev, azim=-60.0)
    assert least_sine(ax, lines) < 0.01
    ax = moorsim.plot.plot_lines_3d(res)
    # Equal scales: the box's sides in proportion to the limits.
    spans = np.array([np.ptp(ax.get_xlim3d()), np.ptp(ax.get_ylim3d()), np.ptp(ax.get_zlim3d())])
    box = np.asarray(ax.get_box_aspect())
    np.testing.assert_allclose(box / box.max(), spans / spans.max(), rtol=1e-9)
    every = np.vstack(lines)
    for k, lim in enumerate((ax.get_xlim3d(), ax.get_ylim3d(), ax.get_zlim3d())):
        assert lim[0] <= every[:, k].min() and every[:, k].max() <= lim[1]
    assert ax.get_zlim3d()[0] <= -oc3.depth
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        assert axis.label.get_text() and label_inside_figure(ax, axis), axis.label.get_text()
    labels = legend_labels(ax)
    assert {"line 1", "line 2", "line 3", "seabed", "vessel (fairlead ring)"} <= set(labels)
    save(ax.figure, tmp_path / "system3d.png")


def test_lines_3d_from_system_and_given_axes(oc3, tmp_path):
    save(moorsim.plot.plot_lines_3d(oc3).figure, tmp_path / "system.png")
    save(moorsim.plot.plot_lines_3d(oc3.statics([10, 0, 0, 0, 0, 0]), linewidth=2).figure, tmp_path / "res.png")
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    assert moorsim.plot.plot_lines_3d(oc3, ax=ax, offset=[0, 0, 0, 0, 0, 30], color_by="tension") is ax
    assert len(fig.axes) == 2  # and the colour bar
    save(fig, tmp_path / "given_axes.png")


def test_overview(oc3, tmp_path):
    fig = moorsim.plot.plot_overview(oc3.statics([20, 0, 0, 0, 0, 0]), title="OC3 at 20 m surge")
    profile, plan, view, bar = fig.axes
    check_axes_2d(profile)
    check_axes_2d(plan)
    assert view.name == "3d" and bar.get_ylabel() == "effective tension (kN)"
    save(fig, tmp_path / "overview.png")


# --- time series ------------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def surge_run(oc3_lines):
    times = np.linspace(0.0, 0.5, 51)
    positions = np.array([oc3_lines.coupled_positions([t, 0, 0, 0, 0, 0]).ravel() for t in times])
    return oc3_lines.simulate(times, positions, relax=False, progress=False)


def test_channel_statistics(surge_run):
    stats = moorsim.plot.channel_statistics(surge_run, start=0.2)
    assert list(stats) == [n for n in surge_run.names if "TEN" in n]
    keep = surge_run.time >= 0.2
    for name, s in stats.items():
        v = surge_run[name][keep]
        assert s["samples"] == 31
        assert s["mean"] == pytest.approx(v.sum() / len(v), rel=1e-12)
        assert s["std"] == pytest.approx(math.sqrt(((v - v.mean()) ** 2).sum() / len(v)), rel=1e-9)
        assert (s["min"], s["max"]) == (v.min(), v.max())
        assert surge_run[name][surge_run.time == s["time_of_max"]][0] == v.max()
    with pytest.raises(ValueError, match="start"):
        moorsim.plot.channel_statistics(surge_run, start=1.0)
    with pytest.raises(KeyError):
        moorsim.plot.channel_statistics(surge_run, channels=["NOPE"])


def test_time_series_with_statistics(surge_run, tmp_path):
    ax = moorsim.plot.plot_time_series(surge_run, channels=["FAIRTEN1", "FAIRTEN2"], start=0.1)
    labels = check_axes_2d(ax)
    stats = moorsim.plot.channel_statistics(surge_run, ["FAIRTEN1", "FAIRTEN2"], start=0.1)
    for name in ("FAIRTEN1", "FAIRTEN2"):
        s = stats[name]
        text = next(label for label in labels if label.startswith(name + ":"))
        for key in ("mean", "std", "min", "max"):
            digits = 3 if key == "std" else 4
            assert f"{key} {s[key] / 1e3:.{digits}g}" in text, text
        assert text.endswith(" kN")
    assert any("not in the statistics" in label for label in labels)
    assert ax.get_xlabel() == "time (s)" and ax.get_ylabel() == "force (kN)"
    save(ax.figure, tmp_path / "series.png")


def test_tensions(surge_run, tmp_path):
    ax = moorsim.plot.plot_tensions(surge_run)
    assert len(ax.get_lines()) == 6 and ax.get_ylabel() == "force (kN)"
    assert legend_labels(ax) == [n for n in surge_run.names if "TEN" in n]
    # Lines 2 and 3 are mirror images in surge: FAIRTEN3 lies on FAIRTEN2 (ANCHTEN3 on ANCHTEN2) and is dashed.
    styles = {line.get_label(): line.get_linestyle() for line in ax.get_lines()}
    assert styles["FAIRTEN2"] == "-" and styles["FAIRTEN3"] == "--" and styles["ANCHTEN3"] == "--", styles
    assert styles["FAIRTEN1"] == "-"
    save(ax.figure, tmp_path / "tensions.png")
    ax = moorsim.plot.plot_tensions(surge_run, channels="FairTen1", scale=1.0)
    assert len(ax.get_lines()) == 1 and ax.get_ylabel() == "force (N)"
    save(ax.figure, tmp_path / "one.png")
    with pytest.raises(KeyError):
        moorsim.plot.plot_tensions(surge_run, channels=["NOPE"])


# --- animation --------------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def recording(oc3_lines):
    times = np.linspace(0.0, 1.0, 41)
    surge = 4.0 * moorsim.build_up_ramp(times)
    positions = np.array([oc3_lines.coupled_positions([x, 0, 0, 0, 0, 0]).ravel() for x in surge])
    return moorsim.plot.record_run(oc3_lines, times, positions, every=8, relax=False)


def test_record_run_matches_simulate(oc3_lines, recording):
    np.testing.assert_allclose(recording.times, [0.0, 0.2, 0.4, 0.6, 0.8, 1.0], rtol=0, atol=1e-12)
    times = np.linspace(0.0, 1.0, 41)
    surge = 4.0 * moorsim.build_up_ramp(times)
    positions = np.array([oc3_lines.coupled_positions([x, 0, 0, 0, 0, 0]).ravel() for x in surge])
    out = oc3_lines.simulate(times, positions, relax=False, progress=False)
    last = recording.frame(len(recording) - 1)
    for k in range(3):
        # FAIRTEN is the net force on the end node: the tension drawn at the fairlead.
        assert last.tensions[k][-1] == pytest.approx(out[f"FAIRTEN{k + 1}"][-1], rel=1e-12)
    np.testing.assert_allclose(last.vessel[:, 0] - recording.frame(0).vessel[:, 0], 4.0, rtol=0, atol=1e-9)


@pytest.mark.parametrize("view", ["profile", "plan", "3d"])
def test_animation_gif(recording, tmp_path, view):
    from PIL import Image  # python3-pil, a dependency of Debian's python3-matplotlib

    path = moorsim.plot.animate(recording, tmp_path / f"run_{view}.gif", view=view, dpi=40)
    data = path.read_bytes()
    assert data[:6] in (b"GIF89a", b"GIF87a")
    with Image.open(path) as gif:
        assert gif.n_frames == len(recording)


def test_animation_gif_without_ffmpeg(recording, tmp_path, monkeypatch):
    monkeypatch.setattr(animation.writers, "is_available", lambda name: False)
    path = moorsim.plot.animate(recording, tmp_path / "run.gif", dpi=40, color_by=None)
    assert path.read_bytes()[:3] == b"GIF"
    with pytest.raises(RuntimeError, match="ffmpeg"):
        moorsim.plot.animate(recording, tmp_path / "run.mp4")


def test_animation_mp4(recording, tmp_path):
    if not animation.writers.is_available("ffmpeg"):
        pytest.skip("ffmpeg is not installed (scripts/install-deps installs it)")
    path = moorsim.plot.animate(recording, tmp_path / "run.mp4", view="3d", dpi=40)
    data = path.read_bytes()
    assert data[4:8] == b"ftyp" and len(data) > 1000


def test_bad_arguments(oc3, recording, tmp_path):
    with pytest.raises(moorsim.InputError, match="plane"):
        moorsim.plot.plot_lines_2d(oc3, plane="zz")
    with pytest.raises(TypeError):
        moorsim.plot.plot_lines_3d("not a system")
    with pytest.raises(TypeError):
        moorsim.plot.plot_tensions(oc3)
    with pytest.raises(moorsim.InputError, match="color_by"):
        moorsim.plot.plot_profiles(oc3, color_by="depth")
    with pytest.raises(moorsim.InputError, match="view"):
        moorsim.plot.animate(recording, tmp_path / "x.gif", view="side")
    with pytest.raises(moorsim.InputError, match=".gif or .mp4"):
        moorsim.plot.animate(recording, tmp_path / "x.avi")
    with pytest.raises(moorsim.InputError, match="every"):
        moorsim.plot.record_run(oc3, [0, 1], np.zeros((2, 9)), every=0)

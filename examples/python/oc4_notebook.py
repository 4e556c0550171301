#!/usr/bin/env python3
"""OC4-DeepCwind semisubmersible moorings, notebook style: statics, stiffness, drawings of the lines
and a 60 s surge response, written as PNG files (and a GIF of the run's profiles).

Each "# %%" cell can be run on its own in an editor that understands cells (VS Code, Spyder,
Jupytext), or the whole script at once:

    /usr/bin/python3 examples/python/oc4_notebook.py [OUTPUT_DIR]

(after `bash scripts/build`, which installs the package; from a build tree, with
PYTHONPATH=build/release/bindings/python). OUTPUT_DIR defaults to ./oc4_notebook_output.

Data (bundled in examples/oc4, see examples/README.md):
- OC4DeepCwindSemi_MAP.dat: the MAP deck of the three catenary chains, in 200 m of water
  (MAP decks carry no depth, hence depth=200). It has no dynamic properties, so
- moordyn.dat, the MoorDyn deck of the same system (OpenFAST r-test md_5MW_OC4Semi),
  is used for the surge response.
"""

# %% Set-up: paths, a non-interactive matplotlib backend (files only).
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import moorsim  # noqa: E402
import moorsim.plot  # noqa: E402

DATA = Path(__file__).resolve().parents[1] / "oc4"
MAP_DECK = DATA / "OC4DeepCwindSemi_MAP.dat"
MOORDYN_DECK = DATA / "moordyn.dat"
DEPTH = 200.0  # m

out_dir = Path(sys.argv[1] if len(sys.argv) > 1 else "oc4_notebook_output")
out_dir.mkdir(parents=True, exist_ok=True)
written = []


def save(fig, name):
    path = out_dir / name
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    written.append(path)


# %% Statics at the reference position: tensions, loads, stiffness.
system = moorsim.System.from_file(MAP_DECK, depth=DEPTH)
res = system.statics()
assert res.converged, res.message
print(system)
print(f"{'line':>4} {'fairlead T (kN)':>16} {'anchor T (kN)':>14} {'on seabed (m)':>14}  profile")
for i, line_id in enumerate(system.line_ids):
    print(
        f"{line_id:>4} {res.fairlead_tension[i] / 1e3:16.3f} {res.anchor_tension[i] / 1e3:14.3f} "
        f"{res.seabed_length[i]:14.3f}  {res.profile[i]}"
    )
print("vessel load (kN, kN m):", np.array2string(res.vessel_load / 1e3, precision=3))
K = system.stiffness()
print("stiffness diagonal (N/m, N m/rad):", np.array2string(np.diag(K), precision=5))

# %% The lines: a report figure (profiles, plan, 3-D, coloured by tension), and the profiles of two
# states overlaid.
fig = moorsim.plot.plot_overview(res, title="OC4-DeepCwind moorings at the reference position")
save(fig, "oc4_overview.png")

ax = moorsim.plot.plot_profiles(res, label="reference position")
moorsim.plot.plot_profiles(system.statics([20, 0, 0, 0, 0, 0]), ax=ax, label="20 m surge")
ax.set_title("profiles, each line in its own vertical plane")
save(ax.figure, "oc4_profiles.png")

# %% Quasi-static surge sweep: fairlead tensions and the restoring force against the offset.
surges = np.linspace(-20.0, 20.0, 41)
results = moorsim.statics_sweep(system, [[x, 0, 0, 0, 0, 0] for x in surges])
assert all(r.converged for r in results)
fig, (tensions, restoring) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
for i, line_id in enumerate(system.line_ids):
    tensions.plot(surges, [r.fairlead_tension[i] / 1e3 for r in results], label=f"line {line_id}",
                  linestyle="--" if i == 2 else "-")  # lines 1 and 3 are mirror images in surge
tensions.set_ylabel("fairlead tension (kN)")
tensions.legend()
tensions.grid(True, linewidth=0.3)
restoring.plot(surges, [r.vessel_load[0] / 1e3 for r in results], color="k")
restoring.set_xlabel("surge offset (m)")
restoring.set_ylabel("surge force on the vessel (kN)")
restoring.grid(True, linewidth=0.3)
save(fig, "oc4_surge_sweep.png")

# %% A 60 s surge response with the lumped-mass model (the MoorDyn deck of the same system).
# The surge x = A sin(2 pi t / T) is faded in over the first RAMP seconds (a smooth ramp, so the
# vessel starts at rest, as the relaxed lines do, instead of with a sudden velocity).
dynamic = moorsim.System.from_file(MOORDYN_DECK, depth=DEPTH)
AMPLITUDE, PERIOD, RAMP, DT = 5.0, 20.0, 10.0, 0.0125  # m, s, s, coupling step s
times = np.arange(0.0, 60.0 + DT / 2, DT)
ramp = np.where(times < RAMP, 0.5 * (1.0 - np.cos(math.pi * times / RAMP)), 1.0)
surge = AMPLITUDE * ramp * np.sin(2 * math.pi * times / PERIOD)
positions = np.array([dynamic.coupled_positions([x, 0, 0, 0, 0, 0]).ravel() for x in surge])
out = dynamic.simulate(times, positions)  # velocities: finite differences of the positions
print(out, "-", out.relaxation["message"])
for name in [f"FAIRTEN{i}" for i in dynamic.line_ids]:
    series = out[name]
    print(f"{name}: {series.min() / 1e3:.1f} to {series.max() / 1e3:.1f} kN")

fig, (motion, response) = plt.subplots(2, 1, figsize=(9, 8), sharex=True, layout="constrained")
motion.plot(times, surge, color="k")
motion.set_ylabel("surge (m)")
motion.grid(True, linewidth=0.3)
# The statistics after the ramp: mean, standard deviation, minimum and maximum of each channel.
moorsim.plot.plot_time_series(out, channels=[f"FAIRTEN{i}" for i in dynamic.line_ids], ax=response,
                              start=RAMP)
response.set_title("fairlead tensions, lumped-mass model")
save(fig, "oc4_surge_response.png")

# %% The first 20 s of the response as an animation of the profiles, coloured by tension.
short = times <= 20.0
recording = moorsim.plot.record_run(dynamic, times[short], positions[short], every=40)
written.append(moorsim.plot.animate(recording, out_dir / "oc4_surge_profiles.gif", dpi=60))

# %% The files written.
for path in written:
    print("wrote", path)

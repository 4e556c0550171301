#!/usr/bin/env python3
"""OC3-Hywind under a prescribed surge, through the Python binding of the module interface.

Reads the MoorDyn deck given on the command line (default examples/oc3/lines.txt, the bundled deck),
finds the initial state by dynamic relaxation (the deck's TmaxIC, CdScaleIC, threshIC), steps 10 s
with coupling step 0.01 s while every vessel point surges as x(t) = 5 sin(2 pi t / 20) m, and prints
each line's fairlead tension at t = 10 s with 17 significant digits ("FAIRTEN<id> <value>"), as
examples/cpp/oc3.cpp, examples/c/oc3.c and examples/fortran do through their interfaces: the same
loop on the same doubles, so the numbers agree bit for bit.

The loop is the loose coupling of the module interface: the inputs (positions and velocities of the
coupled points) at t_n = (n - 1) dt and t_n+1 = n dt go to update_states(), then calc_output() at
t_n+1 gives the outputs.

    /usr/bin/python3 examples/python/oc3.py [MOORDYN_DECK]

(after `bash scripts/build`, which installs the package; from a build tree, with
PYTHONPATH=build/release/bindings/python).
"""

import math
import sys
from pathlib import Path

import moorsim

AMPLITUDE = 5.0  # m
PERIOD = 20.0  # s
DT = 0.01  # coupling step, s
STEPS = 1000  # 10 s

DEFAULT_DECK = Path(__file__).resolve().parents[1] / "oc3" / "lines.txt"


def surge(r0, t):
    """The coupled points' kinematics at time t: the deck positions r0 moved by the surge."""
    w = 2.0 * math.pi / PERIOD
    x, v = AMPLITUDE * math.sin(w * t), AMPLITUDE * w * math.cos(w * t)
    positions = r0.copy()
    positions[:, 0] += x
    velocities = 0.0 * r0
    velocities[:, 0] = v
    return positions, velocities


def main(argv):
    if len(argv) > 2:
        print(f"usage: {argv[0]} [MOORDYN_DECK]", file=sys.stderr)
        return 2
    deck = argv[1] if len(argv) == 2 else DEFAULT_DECK
    try:
        system = moorsim.System.from_file(deck)
        r0 = system.coupled_positions()  # the deck positions: the vessel at zero offset
        fairleads = [f"FAIRTEN{i}" for i in system.line_ids]

        # Init: the fairlead tension of every line as the output channels.
        u = surge(r0, 0.0)
        module = moorsim.Module(system, *u, coupling_step=DT, channels=fairleads)

        # The loose-coupling loop: inputs at t_n and t_n+1, UpdateStates, CalcOutput at t_n+1.
        for k in range(1, STEPS + 1):
            t = (k - 1) * DT
            following = surge(r0, k * DT)
            module.update_states(t, [t, t + DT], [u[0], following[0]], [u[1], following[1]], n=k - 1)
            y = module.calc_output(t + DT, *following)
            u = following
        for name, value in zip(y.channel_names, y.channel_values):
            print("%s %.17g" % (name, value))
        module.end()
    except moorsim.Error as error:
        print(f"error: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

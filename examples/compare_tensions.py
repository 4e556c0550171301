#!/usr/bin/env python3
"""Runs the OC3 examples of several languages and checks that they print the same fairlead tensions.

Each example prints lines "FAIRTEN<id> <value>". By default the values must be identical (the
examples run the same library code on the same doubles); --rtol allows a relative difference.

    compare_tensions.py [--deck lines.txt] --run ./moorsim_example_cpp --run "python3 oc3.py" ...

Without --deck the examples run with no argument: on their default deck, examples/oc3/lines.txt, when run from
the repository root.
"""
import argparse
import shlex
import subprocess
import sys


def tensions(command, deck):
    proc = subprocess.run(shlex.split(command) + ([deck] if deck else []), capture_output=True, text=True, timeout=900)
    if proc.returncode != 0:
        sys.exit(f"{command}: exit status {proc.returncode}\n{proc.stdout}{proc.stderr}")
    values = {}
    for line in proc.stdout.splitlines():
        fields = line.split()
        if len(fields) == 2 and fields[0].startswith("FAIRTEN"):
            values[fields[0]] = float(fields[1])
    if not values:
        sys.exit(f"{command}: printed no FAIRTEN<id> <value> lines:\n{proc.stdout}")
    return values


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--deck", help="the deck given to every example (default: none, their own default)")
    parser.add_argument("--run", action="append", required=True, help="an example's command")
    parser.add_argument("--rtol", type=float, default=0.0, help="relative tolerance (default 0)")
    args = parser.parse_args()
    results = [(command, tensions(command, args.deck)) for command in args.run]
    reference_command, reference = results[0]
    ok = True
    for command, values in results[1:]:
        if values.keys() != reference.keys():
            print(f"{command}: channels {sorted(values)} differ from {sorted(reference)}")
            ok = False
            continue
        for name, value in values.items():
            expected = reference[name]
            if abs(value - expected) > args.rtol * abs(expected):
                print(f"{command}: {name} = {value!r} differs from {reference_command}'s {expected!r} "
                      f"(relative {abs(value - expected) / abs(expected):.3g})")
                ok = False
    for name, value in sorted(reference.items()):
        print(f"{name} {value!r} N (all {len(results)} examples)" if ok else f"{name} {value!r} N")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

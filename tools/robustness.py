#!/usr/bin/env python3
"""A creature against what it was not bred on, as Markdown table cells.

    tools/robustness.py [--flyer FLYER] [--qualify] GENOME

Prints one line of cells, '| a | b | ... |', each from the flyer program:
  --qualify: the shipping rule with a 2 deg banked long flight (flyer qualify --banked-cruise 2,
             strict): "qualifies" or the first reason it does not;
  120 s launched level, banked 2 deg and banked 10 deg (flyer simulate --launch-bank): how each
             ends and when;
  the article's 100 N m roll for one step with 60 s recorded after it (flyer disturb --roll):
             the path, how long it flew after the impulse and the height lost.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def flight(flyer, genome, bank):
    out = subprocess.run([flyer, "simulate", genome, "--seconds", "120", "--launch-bank", str(bank), "--json"],
                         capture_output=True, text=True, check=True).stdout
    j = json.loads(out)
    return f"{j['end_reason']} {j['flight_time_s']:.1f} s"


def roll(flyer, genome, work):
    out = os.path.join(work, "roll")
    subprocess.run([flyer, "disturb", genome, "--roll", "--torque", "100", "--after-steps", "6000",
                    "--no-render", "--quiet", "--out", out], capture_output=True, check=True)
    m = json.load(open(os.path.join(out, "metrics.json")))[0]
    return f"{m['path']} after {m['flown_after_impulse_s']:g} s, lost {m['altitude_lost_m']:.1f} m"


def qualify(flyer, genome):
    # Exit 3: it does not qualify; the first line says why.
    p = subprocess.run([flyer, "qualify", genome, "--banked-cruise", "2", "--threads", "1"],
                       capture_output=True, text=True)
    if p.returncode not in (0, 3):
        raise RuntimeError(p.stderr.strip())
    first = p.stdout.splitlines()[0] if p.stdout else ""
    return first.split(": ", 1)[1] if ": " in first else first


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--flyer", default="build/apps/flyer/flyer")
    ap.add_argument("--qualify", action="store_true")
    ap.add_argument("genome")
    a = ap.parse_args()
    cells = [qualify(a.flyer, a.genome)] if a.qualify else []
    cells += [flight(a.flyer, a.genome, bank) for bank in (0, 2, 10)]
    with tempfile.TemporaryDirectory() as work:
        cells.append(roll(a.flyer, a.genome, work))
    print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())

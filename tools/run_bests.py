#!/usr/bin/env python3
"""Each run's generation bests side by side, as a Markdown table.

    tools/run_bests.py [--flyer FLYER] [--at 0,10,20] RUN...

For each run folder (flyer evolve --out) and each generation asked for that it has reached
(default: every tenth and its last), one row: the best's fitness, its flight time and V/V_mp
(stats.csv's best_* columns), and its mass, wing loading, wingbeat frequency and segment count
(flyer info of best/gen_NNNN.json).
"""
import argparse
import csv
import json
import os
import subprocess
import sys


def info(flyer, genome):
    out = subprocess.run([flyer, "info", genome, "--json"], capture_output=True, text=True,
                         check=True).stdout
    return json.loads(out)


def best_file(run, generation):
    return os.path.join(run, "best", "gen_%04d.json" % generation)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--flyer", default="build/apps/flyer/flyer")
    p.add_argument("--at", help="comma-separated generations (default: every 10th and the last)")
    p.add_argument("runs", nargs="+")
    a = p.parse_args()
    print("| run | generation | best fitness | its flight (s) | V/V_mp | mass (kg) | loading (g/cm²) "
          "| frequency (Hz) | segments |")
    print("|---|---|---|---|---|---|---|---|---|")
    for run in a.runs:
        stats_path = os.path.join(run, "stats.csv")
        if not os.path.isfile(stats_path):
            sys.exit(f"{stats_path}: no such file (a flyer evolve --out folder was expected)")
        rows = {int(r["generation"]): r for r in csv.DictReader(open(stats_path))}
        last = max(rows)
        wanted = [int(g) for g in a.at.split(",")] if a.at else sorted(
            set(range(0, last + 1, 10)) | {last})
        for g in wanted:
            if g not in rows or not os.path.isfile(best_file(run, g)):
                continue
            r = rows[g]
            i = info(a.flyer, best_file(run, g))
            print(f"| {os.path.basename(os.path.normpath(run))} | {g} | "
                  f"{float(r['best_fitness']):.4f} | {float(r['best_flight_time_s']):.1f} | "
                  f"{float(r['best_speed_ratio']):.2f} | {i['mass_kg']:.2f} | "
                  f"{i['wing_loading_g_cm2']:.3f} | {i['frequency_hz']:.2f} | {i['segments']} |")


if __name__ == "__main__":
    main()

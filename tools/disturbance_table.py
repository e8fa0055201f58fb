#!/usr/bin/env python3
"""The article's disturbance experiments (Figs. 18-22) on creatures, as Markdown tables.

    tools/disturbance_table.py [--flyer FLYER] GENOME...

For each creature, flyer disturb with its defaults (2 s of steady flight, 2000 steps recorded
after the impulse): pitch up and down, 10 N m for 10 steps with gravity off, and a roll of
100, 200 and 300 N m for one step with gravity on. Prints two tables:
  pitch: the peak deviation and when it comes after the impulse, how many times the deviation
         changes sign after the peak (0: no oscillation), the mean deviation over the last 5 s
         of the window (the offset it settles at), and when it comes back within 10% of its
         peak for good (return_within_10pct_s; "never" within the window);
  roll:  metrics.json's path (levels_out, flat_spiral, falling_spiral, crash), the height lost
         against the undisturbed twin, for a levelling out when the bank came back within 10%
         of its peak for good, for a spiral the heading's turn over the window, and for a crash
         when it came after the impulse.
The flights run one a core. With --check MARKDOWN it prints nothing but each creature row
that MARKDOWN does not hold verbatim (or followed by more cells), and exits 1 if there is one.
"""
import argparse
import concurrent.futures
import csv
import json
import os
import subprocess
import sys
import tempfile


def disturb(flyer, genome, kind, out):
    args = [flyer, "disturb", genome, "--no-render", "--quiet", "--out", out]
    args += ["--roll"] if kind == "roll" else ["--pitch", kind, "--no-gravity"]
    subprocess.run(args, capture_output=True, check=True)
    return json.load(open(os.path.join(out, "metrics.json")))


def profile(folder):
    """deviation_deg and time_s of the one run in folder (its sub-folder's profile.csv)."""
    sub = [d for d in os.listdir(folder) if os.path.isdir(os.path.join(folder, d))]
    rows = list(csv.DictReader(open(os.path.join(folder, sub[0], "profile.csv"))))
    return [float(r["time_s"]) for r in rows], [float(r["deviation_deg"]) for r in rows]


def pitch_cells(m, folder):
    t, dev = profile(folder)
    peak_at = max(range(len(dev)), key=lambda i: abs(dev[i]))
    after = [d for d in dev[peak_at:] if d != 0.0]
    changes = sum(1 for a, b in zip(after, after[1:]) if (a < 0) != (b < 0))
    last = [d for ti, d in zip(t, dev) if ti >= t[-1] - 5.0]
    ret = m["return_within_10pct_s"]
    return (f"{m['peak_deviation_deg']:.1f}° at {t[peak_at]:.2f} s, {changes} sign change{'' if changes == 1 else 's'}, "
            f"{sum(last) / len(last):.1f}° at the end, " + (f"back at {ret:.2f} s" if ret is not None else "not back"))


def roll_cell(m):
    if m["crashed"]:
        return f"crash {m['flown_after_impulse_s']:g} s after"
    lost = f"{round(m['altitude_lost_m'], 1) + 0.0:.1f} m lost"  # + 0.0: no "-0.0"
    if m["path"] == "levels_out":
        return f"levels out at {m['return_within_10pct_s']:.2f} s, {lost}"
    return f"{m['path'].replace('_', ' ')}, {abs(m['heading_change_deg']):.0f}° turned, {lost}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--flyer", default="build/apps/flyer/flyer")
    ap.add_argument("--check", metavar="MARKDOWN", help="exit 1 unless MARKDOWN holds every creature row")
    ap.add_argument("genomes", nargs="+")
    a = ap.parse_args()
    out = []
    with tempfile.TemporaryDirectory() as work:
        jobs = {}
        with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
            for i, g in enumerate(a.genomes):
                for kind in ("up", "down", "roll"):
                    folder = os.path.join(work, f"{i}-{kind}")
                    jobs[(i, kind)] = (folder, pool.submit(disturb, a.flyer, g, kind, folder))
        name = lambda g: os.path.splitext(os.path.basename(g))[0]
        out += ["| creature | pitch up | pitch down |", "|---|---|---|"]
        for i, g in enumerate(a.genomes):
            cells = [pitch_cells(jobs[(i, k)][1].result()[0], jobs[(i, k)][0]) for k in ("up", "down")]
            out.append(f"| {name(g)} | " + " | ".join(cells) + " |")
        out += ["", "| creature | 100 N·m | 200 N·m | 300 N·m |", "|---|---|---|---|"]
        for i, g in enumerate(a.genomes):
            runs = jobs[(i, "roll")][1].result()
            out.append(f"| {name(g)} | " + " | ".join(roll_cell(m) for m in runs) + " |")
    if a.check:
        # A row is held verbatim, or as the start of a row with more columns (the article's).
        held = open(a.check, encoding="utf-8").read().split("\n")
        missing = [r for r in out if r.startswith("| ") and not r.startswith("| creature") and
                   not any(line == r or line.startswith(r + " ") for line in held)]
        for r in missing:
            print(f"disturbance_table: {a.check} does not hold what flyer prints today: {r}")
        return 1 if missing else 0
    print("\n".join(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())

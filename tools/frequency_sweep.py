#!/usr/bin/python3
"""What a creature's wingbeat frequency buys under the fitness of SPEC section 9.

Flies each genome with only its cycle period changed, over frequencies spread across its
species' range, each flight checked with `flyer converge --flights 2` (n and 2n sub-steps), and
writes one CSV row per genome and frequency: the verdict, how the flight ended, the fitness
and the mean of each term of eq. (13). With --torque-mgb X the species' largest motor torque
(motor_max_torque_mgb, ours) is X instead, through a copy of the species file.

  tools/frequency_sweep.py GENOME... [--points 8 | --frequencies F,F,...] [--torque-mgb X]
                           [--seconds 45] [--flyer build/apps/flyer/flyer] --csv OUT.csv

--frequencies flies those (Hz, inside the species' range) instead of --points spread over it,
for a closer look at part of the range; the own frequency is always flown too.
"""
import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TERMS = ("speed_term", "equilibrium_term", "moment_term", "torque_term")


def species_file(name):
    """The species file a genome names: a path, or a name in the assets' species/ (as flyer
    finds it: $FLYER_ASSETS, else this checkout's assets/)."""
    if name.endswith(".json") or os.sep in name:
        return name
    assets = os.environ.get("FLYER_ASSETS") or os.path.join(ROOT, "assets")
    return os.path.join(assets, "species", name + ".json")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("genomes", nargs="+")
    ap.add_argument("--points", type=int, default=8, help="frequencies across the range")
    ap.add_argument("--frequencies", help="F,F,...: these frequencies (Hz) instead of --points")
    ap.add_argument("--torque-mgb", type=float, help="motor_max_torque_mgb for the flights")
    ap.add_argument("--seconds", type=float, default=45.0)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--flyer", default=os.path.join(ROOT, "build", "apps", "flyer", "flyer"))
    ap.add_argument("--csv", required=True)
    a = ap.parse_args()
    if a.points < 2:
        ap.error("--points: expected 2 or more")  # exit 2, as flyer's bad input
    chosen = None
    if a.frequencies is not None:
        try:
            chosen = [float(f) for f in a.frequencies.split(",")]
        except ValueError:
            ap.error(f"--frequencies: \"{a.frequencies}\" is not a list of numbers (Hz), "
                     "for example 4.5,5,5.5")

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for path in a.genomes:
            try:
                genome = json.load(open(path))
                species = json.load(open(species_file(genome["species"])))
            except (OSError, ValueError, KeyError, TypeError) as e:
                print(f"frequency_sweep.py: {path}: {e}", file=sys.stderr)
                sys.exit(2)
            if a.torque_mgb is not None:
                species["motor_max_torque_mgb"] = a.torque_mgb
                species_path = os.path.join(tmp, "species.json")
                json.dump(species, open(species_path, "w"))
                genome["species"] = species_path
            lo, hi = species["frequency_hz"]
            own = round(1.0 / genome["cycle_period"], 6)
            if chosen is None:
                spread = {round(lo + (hi - lo) * k / (a.points - 1), 6) for k in range(a.points)}
            else:
                outside = [f for f in chosen if not lo <= f <= hi]
                if outside:
                    print(f"frequency_sweep.py: {path}: --frequencies: {outside[0]:g} Hz is "
                          f"outside the species' range, {lo:g}-{hi:g} Hz", file=sys.stderr)
                    sys.exit(2)
                spread = {round(f, 6) for f in chosen}
            freqs = sorted(spread | {own})
            files = []
            for k, f in enumerate(freqs):
                # The creature's own frequency flies its own period, bit for bit.
                g = dict(genome, cycle_period=genome["cycle_period"] if f == own else 1.0 / f)
                files.append(os.path.join(tmp, f"g{k}.json"))
                json.dump(g, open(files[-1], "w"))
            out = subprocess.run([a.flyer, "converge", *files, "--seconds", str(a.seconds),
                                  "--flights", "2", "--threads", str(a.threads), "--json"],
                                 capture_output=True, text=True)
            if out.returncode not in (0, 3):  # 3: a flight not converged, a result here
                print(f"frequency_sweep.py: {path}: {out.stderr.strip()}", file=sys.stderr)
                sys.exit(out.returncode)
            for f, check in zip(freqs, json.loads(out.stdout)):
                fl = check["flights"][0]
                e = fl["evaluation"]
                rows.append({"genome": genome.get("name") or path, "frequency_hz": f,
                             "own": f == own, "converged": check["converged"],
                             "substeps": fl["substeps"], "end": fl["end_reason"],
                             "flight_time_s": fl["flight_time_s"],
                             "altitude_start_m": fl["altitude_start_m"],
                             "altitude_end_m": fl["altitude_end_m"],
                             "speed_ratio": e["speed_ratio"], "fitness": e["fitness"],
                             **{t: e[t] for t in TERMS}})  # repr: exact doubles
                print(",".join(str(v) for v in rows[-1].values()), file=sys.stderr)
    tmp_csv = a.csv + ".tmp"
    with open(tmp_csv, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp_csv, a.csv)


if __name__ == "__main__":
    main()

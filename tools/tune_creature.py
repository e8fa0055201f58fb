#!/usr/bin/env python3
"""Tunes a hand-designed creature by simulation: how the shipped glider and flapper of each
species were made.

The design is a zigzag wing of four to six segments (ap = 1 throughout, each segment beta away
from the lateral direction), a tail, and dihedral controllers with two points each (a mean, an
amplitude and a phase lag per segment). A (1+1) evolution strategy with step-size adaptation
changes those few numbers, simulating each candidate with `flyer simulate --json --csv`, and
keeps the best. The scores:
  flapper: fly the requested seconds from the eq. (14) altitude without crashing, stay level,
           cruise near V_mp, keep the attitude calm;
  glider:  from a high launch, glide the requested seconds without tumbling, at the flattest
           glide and steadiest attitude.
Wing loading and aspect ratio must stay in the species' ranges.

usage: tools/tune_creature.py --flyer build/apps/flyer/flyer --species medium --kind flapper
                              --evals 600 --seed 1 --out assets/creatures/medium/flapper.json
"""
import argparse
import csv
import json
import math
import os
import random
import subprocess
import sys
import tempfile

# name: (start value, low, high) per species; lengths in metres.
DESIGNS = {
    "small": dict(L=(0.1, 0.06, 0.2), ratio=(0.2, 0.1, 0.3), root=(0.5, 0.2, 0.9),
                  wh=(0.5, 0.0, 2.0), wf=(0.1, -0.4, 0.4), tail=(1.0, 0.0, 1.5),
                  period=(0.2, 0.05, 1.0), seg=(0.09, 0.002, 0.1), nseg=6),
    "medium": dict(L=(0.4, 0.2, 0.8), ratio=(0.12, 0.1, 0.3), root=(0.5, 0.2, 0.9),
                   wh=(0.5, 0.0, 2.0), wf=(0.1, -0.4, 0.4), tail=(1.0, 0.0, 1.5),
                   period=(0.33, 0.125, 1.0), seg=(0.3, 0.02, 0.5), nseg=4),
    "heavy": dict(L=(0.9, 0.5, 1.0), ratio=(0.13, 0.1, 0.3), root=(0.5, 0.2, 0.9),
                  wh=(0.5, 0.0, 2.0), wf=(0.1, -0.4, 0.4), tail=(1.0, 0.0, 1.5),
                  period=(0.9, 0.25, 2.0), seg=(0.8, 0.3, 1.5), nseg=4),
}
RANGES = {"small": ((0.1, 0.5), (1, 20)), "medium": ((0.3, 1.0), (3, 20)),
          "heavy": ((0.5, 1.5), (3, 20))}


def parameters(species, kind):
    d = DESIGNS[species]
    p = {k: list(d[k]) for k in ("L", "ratio", "root", "wh", "wf", "tail", "period")}
    p["beta"] = [0.85, 0.83, 1.35]
    for i in range(d["nseg"]):
        p[f"len{i}"] = list(d["seg"])
        flap = kind == "flapper"
        p[f"amp{i}"] = [0.25 if (flap and i == 0) else (0.08 if flap else 0.0), 0.0, 0.6]
        p[f"mean{i}"] = [0.0, -0.4, 0.4]
        p[f"lag{i}"] = [0.05 * i, -0.5, 0.5]
    if kind == "glider":  # the glider only shivers its last segment (an oscillating pair)
        for i in range(d["nseg"]):
            p.pop(f"amp{i}")
            p.pop(f"lag{i}")
    return p


def genome(species, kind, x):
    d = DESIGNS[species]
    L = x["L"]
    beta = x["beta"]
    segs = []
    for i in range(d["nseg"]):
        psi = math.pi / 2 - beta if i == 0 else math.pi - 2 * beta
        mean = x[f"mean{i}"]
        if kind == "flapper":
            amp = x[f"amp{i}"]
            lag = x[f"lag{i}"] % 1.0
            pts = [{"u": round(mean + amp, 6), "phase": round(lag, 6)},
                   {"u": round(mean - amp, 6), "phase": round((lag + 0.5) % 1.0, 6)}]
            if amp == 0.0:
                pts = pts[:1]
        elif i == d["nseg"] - 1:
            pts = [{"u": round(mean + 0.02, 6), "phase": 0.0},
                   {"u": round(mean - 0.02, 6), "phase": 0.5}]
        else:
            pts = [{"u": round(mean, 6), "phase": 0.0}]
        pts.sort(key=lambda p: p["phase"])
        segs.append({"length": round(x[f"len{i}"], 6), "ap": 1, "psi": round(psi, 6),
                     "joint": "dihedral", "dihedral": pts})
    R = x["ratio"] * L
    return {
        "format": "flyer-genome", "version": 1, "name": f"{species}-{kind}", "species": species,
        "body": {"length": round(L, 6), "radius_ratio": round(x["ratio"], 6)},
        "wing_root": {"length": round(x["root"] * L, 6), "height": round(x["wh"] * R, 6),
                      "forward": round(x["wf"] * L, 6)},
        "tail": {"radius": round(x["tail"] * L, 6)},
        "cycle_period": round(x["period"], 6), "mutation_rate": 0.5, "segments": segs,
    }


def run(flyer, path, seconds, extra, workdir):
    csv_path = os.path.join(workdir, "t.csv")
    out = subprocess.run([flyer, "simulate", path, "--seconds", str(seconds), "--json", "--csv",
                          csv_path] + extra, capture_output=True, text=True)
    if out.returncode != 0:
        return None, None
    rows = list(csv.DictReader(open(csv_path)))
    return json.loads(out.stdout), rows


def score(species, kind, g, flyer, seconds, workdir):
    path = os.path.join(workdir, "g.json")
    json.dump(g, open(path, "w"))
    info = subprocess.run([flyer, "info", path, "--json"], capture_output=True, text=True)
    if info.returncode != 0:
        return -1e9, "invalid: " + info.stderr.strip().splitlines()[0]
    m = json.loads(info.stdout)
    if not m["viable"]:
        return -1e9, "not viable"
    (wl_lo, wl_hi), (ar_lo, ar_hi) = RANGES[species]
    penalty = 0.0
    for v, lo, hi in ((m["wing_loading_g_cm2"], wl_lo * 1.05, wl_hi * 0.95),
                      (m["aspect_ratio"], ar_lo * 1.05, ar_hi * 0.95)):
        if v < lo:
            penalty += 10 * (lo - v) / lo
        if v > hi:
            penalty += 10 * (v - hi) / hi
    extra = ["--altitude", "1000"] if kind == "glider" else []
    summary, rows = run(flyer, path, seconds, extra, workdir)
    if summary is None:
        return -1e9, "simulate failed"
    roll = max(abs(float(r["roll_deg"])) for r in rows)
    pitch = [float(r["pitch_deg"]) for r in rows]
    half = len(pitch) // 2
    pitch_swing = max(pitch[half:]) - min(pitch[half:])
    t = summary["flight_time_s"]
    vmp = summary["v_mp_m_s"]
    s = 10.0 * t / seconds - penalty - 0.02 * roll - 0.02 * pitch_swing
    if kind == "flapper":
        if summary["end_reason"] == "completed":
            z0, z1 = summary["altitude_start_m"], summary["altitude_end_m"]
            s += 5.0 - 3.0 * abs(z1 - z0) / z0 + 2.0 * min(1.0, summary["mean_speed_m_s"] / vmp)
            s += 2.0 * min(1.0, summary["altitude_min_m"] / z0)
    else:
        if summary["end_reason"] == "completed":
            z = [float(r["com_z_m"]) for r in rows]
            x = [float(r["com_x_m"]) for r in rows]
            glide = (z[half] - z[-1]) / max(1e-9, x[-1] - x[half])
            speed = summary["mean_speed_m_s"] / vmp
            s += 5.0 - 5.0 * glide - 2.0 * abs(1.0 - speed) - 0.05 * max(abs(p) for p in pitch)
    return s, (f"{summary['end_reason']} t={t:.2f} v/vmp={summary['mean_speed_m_s'] / vmp:.2f} "
               f"z {summary['altitude_start_m']:.1f}->{summary['altitude_end_m']:.1f} "
               f"roll {roll:.1f} pitch swing {pitch_swing:.1f} "
               f"WL {m['wing_loading_g_cm2']:.3f} AR {m['aspect_ratio']:.2f}")


def save(path, g, x):
    """Writes the genome (and its design parameters beside it) on every improvement."""
    for target, text in ((path, json.dumps(g, indent=2) + "\n"),
                         (path + ".params.json", json.dumps(x, indent=1) + "\n")):
        with open(target + ".tmp", "w") as f:
            f.write(text)
        os.replace(target + ".tmp", target)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--flyer", default="build/apps/flyer/flyer")
    ap.add_argument("--species", required=True, choices=sorted(DESIGNS))
    ap.add_argument("--kind", required=True, choices=["flapper", "glider"])
    ap.add_argument("--evals", type=int, default=600)
    ap.add_argument("--seconds", type=float, default=12.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--start", help="start from this genome's parameters (JSON of x)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    p = parameters(a.species, a.kind)
    x = {k: v[0] for k, v in p.items()}
    if a.start:
        x.update(json.load(open(a.start)))
    sigma = 0.15
    with tempfile.TemporaryDirectory() as work:
        best, why = score(a.species, a.kind, genome(a.species, a.kind, x), a.flyer, a.seconds, work)
        print(f"start {best:.3f} {why}", flush=True)
        for i in range(a.evals):
            y = dict(x)
            for k in rng.sample(sorted(p), k=rng.randint(1, 4)):
                lo, hi = p[k][1], p[k][2]
                y[k] = min(hi, max(lo, y[k] + rng.gauss(0.0, sigma) * (hi - lo)))
            s, w = score(a.species, a.kind, genome(a.species, a.kind, y), a.flyer, a.seconds, work)
            if s > best:
                best, x, why = s, y, w
                sigma = min(0.3, sigma * 1.5)
                print(f"{i:5d} {best:.3f} {why}", flush=True)
                save(a.out, genome(a.species, a.kind, x), x)
            else:
                sigma = max(0.005, sigma * 0.97)
    save(a.out, genome(a.species, a.kind, x), x)
    print("best", best, why)
    print("wrote", a.out)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Which part of eq. (12) moves a run's mean fitness over the generations.

    tools/fitness_terms.py RUN_DIR... [--at 0,5,10,20,40,80,150]

From each run's stats.csv (population means) and config.json (k_b, k_i, T_eval): the flight
term k_b t_b / T_eval, and the flown-steps term (2 - k_b) / sum(k_i) * (k1 zeta + k2 eq + k3 mom
+ k4 torque), with zeta taken as min(mean V/V_mp, 1), which overstates it where a population
spreads about V_mp; the rest of the mean fitness is the morphological penalty, clapping's
halving and that approximation. Prints, per run, a Markdown table at the given generations
(with the share of the generation's children out of the wing-loading or aspect-ratio range, and
the best creature's fitness and flight term) and how much of the rise of the mean fitness from
generation 0 each term makes.
"""
import csv
import json
import sys


def terms(run):
    config = json.load(open(f"{run}/config.json"))
    fit = config["run"]["eval"]["fitness"]
    kb, k = fit["kb"], [fit["k1"], fit["k2"], fit["k3"], fit["k4"]]
    t_eval = fit["eval_seconds"]
    out = []
    for r in csv.DictReader(open(f"{run}/stats.csv")):
        flight = kb * float(r["mean_flight_time_s"]) / t_eval
        zeta = min(float(r["mean_speed_ratio"]), 1.0)
        parts = [zeta, float(r["mean_equilibrium"]), float(r["mean_moment"]), float(r["mean_torque"])]
        steps = (2 - kb) / sum(k) * sum(ki * p for ki, p in zip(k, parts))
        mean = float(r["mean_fitness"])
        best = float(r["best_fitness"])
        best_flight = kb * float(r["best_flight_time_s"]) / t_eval
        morph = int(r["morph_errors"]) / max(1, int(r["generation_evaluations"]))
        out.append((int(r["generation"]), mean, flight, steps, mean - flight - steps, best,
                    best_flight, morph))
    return config.get("species", run), out


def main(argv):
    at = [0, 5, 10, 20, 40, 80, 150]
    runs = []
    i = 0
    while i < len(argv):
        if argv[i] == "--at":
            at = [int(x) for x in argv[i + 1].split(",")]
            i += 2
        else:
            runs.append(argv[i])
            i += 1
    if not runs:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    for run in runs:
        species, rows = terms(run)
        by_gen = {r[0]: r[1:] for r in rows}
        print(f"{run} ({species})\n")
        print("| generation | mean fitness | flight term | flown-steps term | the rest | "
              "children out of the wing ranges | best fitness | of it, the best's flight term |")
        print("|---|---|---|---|---|---|---|---|")
        for g in at:
            if g in by_gen:
                m, f, s, rest, best, best_flight, morph = by_gen[g]
                print(f"| {g} | {m:.3f} | {f:.3f} | {s:.3f} | {rest:.3f} | {100 * morph:.0f}% | "
                      f"{best:.3f} | {best_flight:.3f} |")
        g0 = by_gen[rows[0][0]]
        for g in at[1:]:
            if g not in by_gen:
                continue
            m, f, s, rest = by_gen[g][:4]
            rise = m - g0[0]
            if abs(rise) > 1e-9:
                print(f"\nfrom generation {rows[0][0]} to {g}: mean fitness {rise:+.3f}, of it the "
                      f"flight term {100 * (f - g0[1]) / rise:.0f}%, the flown-steps term "
                      f"{100 * (s - g0[2]) / rise:.0f}%, the rest {100 * (rest - g0[3]) / rise:.0f}%",
                      end="")
        print("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

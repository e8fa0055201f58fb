#!/usr/bin/env python3
"""Markdown tables for docs/RESULTS.md, from evolution run directories and shipped genomes.

usage: tools/results_tables.py --flyer build/apps/flyer/flyer --run small=runs/small \
           --run medium=runs/medium --run heavy=runs/heavy > tables.md

Every number comes from the run directories (config.json, stats.csv) or from running the
flyer program on the shipped genomes (flyer info, flyer simulate for 45 s)."""
import argparse
import csv
import json
import subprocess

PREFIX = {"small": "S", "medium": "M", "heavy": "H"}


def flyer_json(flyer, *args):
    out = subprocess.run([flyer, *args, "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def run_section(species, run):
    cfg = json.load(open(f"{run}/config.json"))
    rows = list(csv.DictReader(open(f"{run}/stats.csv")))
    last = rows[-1]
    wall = sum(float(r["wall_s"]) for r in rows)
    first45 = next((r["generation"] for r in rows if float(r["best_flight_time_s"]) >= 45.0), "-")
    print(f"### {species}\n")
    print(f"Population {cfg['population']} on a {cfg['grid']} torus, {cfg['run']['matings_per_generation']}"
          f" matings per generation, T_eval {cfg['eval_seconds']} s, seed {cfg['seed']}, fitness mean "
          f"over {cfg['run']['eval']['fitness']['mean_over']} steps, {cfg['program']}. "
          f"{last['generation']} generations, {last['evaluations']} evaluations, "
          f"{wall / 3600:.1f} h of wall time on {cfg['threads']} thread(s). "
          f"First 45 s flight: generation {first45}.\n")
    print("| generation | best fitness | mean fitness | best flight (s) | mean flight (s) | mean V/V_mp | morph errors | clapping | early stops |")
    print("|---|---|---|---|---|---|---|---|---|")
    marks = [0, 5, 10, 25, 50, 100, 200, 300, 500, 750, 1000, 1500, 2000, 3000]
    shown = [r for r in rows if int(r["generation"]) in marks] + ([last] if int(last["generation"]) not in marks else [])
    for r in shown:
        print(f"| {r['generation']} | {float(r['best_fitness']):.3f} | {float(r['mean_fitness']):.3f} | "
              f"{float(r['best_flight_time_s']):.1f} | {float(r['mean_flight_time_s']):.1f} | "
              f"{float(r['mean_speed_ratio']):.2f} | {r['morph_errors']} | {r['clapping']} | {r['early_terminated']} |")
    print()


def creature_table(flyer, assets, species_list):
    print("| name | mass (kg) | wing area (m²) | half span (m) | wing loading (g/cm²) | AR | "
          "frequency (Hz) | average speed (m/s) | V_mp (m/s) | V/V_mp | 45 s flight |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for species in species_list:
        for k in range(1, 5):
            g = f"{assets}/creatures/{species}/{PREFIX[species]}{k}.json"
            info = flyer_json(flyer, "info", g)
            sim = flyer_json(flyer, "simulate", g, "--seconds", "45")
            print(f"| {PREFIX[species]}{k} | {info['mass_kg']:.3f} | {info['wing_area_m2']:.4f} | "
                  f"{info['half_span_m']:.3f} | {info['wing_loading_g_cm2']:.3f} | {info['aspect_ratio']:.2f} | "
                  f"{info['frequency_hz']:.2f} | {sim['mean_speed_m_s']:.2f} | {sim['v_mp_m_s']:.2f} | "
                  f"{sim['mean_speed_m_s'] / sim['v_mp_m_s']:.2f} | {sim['end_reason']} {sim['flight_time_s']:.1f} s |")
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--flyer", default="build/apps/flyer/flyer")
    ap.add_argument("--assets", default="assets")
    ap.add_argument("--run", action="append", default=[], help="SPECIES=RUN_DIR")
    a = ap.parse_args()
    runs = [r.split("=", 1) for r in a.run]
    for species, run in runs:
        run_section(species, run)
    creature_table(a.flyer, a.assets, [s for s, _ in runs])


if __name__ == "__main__":
    main()

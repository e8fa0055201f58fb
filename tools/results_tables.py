#!/usr/bin/env python3
"""Markdown tables for docs/RESULTS.md, from evolution run directories and shipped genomes.

usage: tools/results_tables.py [--flyer build/apps/flyer/flyer] [--run SPECIES=RUN_DIR ...]
           [--species SPECIES ...] [--summary] [--check MARKDOWN] > tables.md

Each --run (a run directory, or its copy in docs/results/) prints the run's settings and its
statistics at a few generations; then the table of the shipped creatures of the --species
(by default those of the runs, or all three without runs). Every number comes from the run
directories (config.json, stats.csv) or from running the flyer program on the shipped genomes
(flyer info, flyer simulate for 45 s).

--summary prints the summary table of docs/RESULTS.md instead of Table 2: for each creature
flyer info's mass, loading and frequency, V/V_mp of its 45 s flight, St of that flight (flyer
strouhal), how a 120 s flight ends level and launched banked 2 deg (flyer simulate
--launch-bank 2) and the article's roll at its smallest torque (flyer disturb --roll --torque
100 --no-render: its path, when it levels out, the height lost). --check compares the table
with the one between MARKDOWN's table2 (or, with --summary, summary) markers.

--lateral prints the rows of the lateral-stability table instead: the largest roll of a 120 s
flight undisturbed and after a roll torque of 0.01 N m for one step at step 200 (flyer simulate
--csv, roll_deg; --impulse torque:200:1:0.01,0,0:body), how the 120 s launched banked 2 deg
and a 300 s flight end. With --check it prints each row MARKDOWN does not hold verbatim and
exits 1 if there is one (the table there holds other creatures' rows too)."""
import argparse
import concurrent.futures
import csv
import difflib
import json
import os
import subprocess
import sys
import tempfile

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


def qualify_flights(path):
    """The 45 s flights at the creatures' sub-steps from `flyer qualify --json` output (the
    evaluation's first flight), by genome file."""
    return {os.path.abspath(q["file"]): q["evaluation"]["flights"][0] for q in json.load(open(path))}


def creature_table(flyer, assets, species_list, flown=None):
    rows = []
    rows.append("| name | mass (kg) | wing area (m²) | half span (m) | wing loading (g/cm²) | AR | "
          "frequency (Hz) | average speed (m/s) | V_mp (m/s) | V/V_mp | 45 s flight |")
    rows.append("|---|---|---|---|---|---|---|---|---|---|---|")
    names = [(species, f"{PREFIX[species]}{k}") for species in species_list for k in range(1, 5)]

    def row(name):
        species, short = name
        g = f"{assets}/creatures/{species}/{short}.json"
        info = flyer_json(flyer, "info", g)
        if flown and os.path.abspath(g) not in flown:
            raise SystemExit(f"results_tables: the qualify JSON has no flight of {g}")
        sim = flown[os.path.abspath(g)] if flown else flyer_json(flyer, "simulate", g, "--seconds", "45")
        return (f"| {short} | {info['mass_kg']:.3f} | {info['wing_area_m2']:.4f} | "
                f"{info['half_span_m']:.3f} | {info['wing_loading_g_cm2']:.3f} | {info['aspect_ratio']:.2f} | "
                f"{info['frequency_hz']:.2f} | {sim['mean_speed_m_s']:.2f} | {sim['v_mp_m_s']:.2f} | "
                f"{sim['mean_speed_m_s'] / sim['v_mp_m_s']:.2f} | {sim['end_reason']} {sim['flight_time_s']:.1f} s |")

    # One flight a core; the rows keep the creatures' order.
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        rows += pool.map(row, names)
    return rows


def ends(sim, survived):
    """How a flight of flyer simulate --json ends: `survived`, or where it stopped."""
    if sim["end_reason"] == "completed":
        return survived
    verb = "crashes" if sim["end_reason"] == "crashed" else f"ends {sim['end_reason']}"
    return f"{verb} at {sim['flight_time_s']:.1f} s"


def roll_cell(m):
    """The summary's roll column from flyer disturb's metrics.json: the path, when the bank
    comes back within 10% of its peak, the height lost against the undisturbed twin."""
    lost = m["altitude_lost_m"]
    lost_text = "no height lost" if lost <= 0 else f"{lost:.2g} m lost"
    if m["path"] == "levels_out":
        return f"levels out at {m['return_within_10pct_s']:.3g} s, {lost_text}"
    if m["path"] in ("flat_spiral", "falling_spiral"):
        return f"{m['path'].replace('_', ' ')}, {lost_text}"
    if m["path"] == "crash":
        over = "rolls over, " if abs(m["peak_deviation_deg"]) >= 90 else ""
        return f"{over}crashes {m['flown_after_impulse_s']:.4g} s after"
    raise SystemExit(f"results_tables: unknown roll path {m['path']!r}")


def summary_table(flyer, assets, species_list):
    rows = ["| creature | mass (kg) | loading (g/cm²) | frequency (Hz) | V/V_mp | St | 120 s | "
            "launched banked 2° | 100 N·m of roll (2000 steps after) |",
            "|---|---|---|---|---|---|---|---|---|"]
    names = [(species, f"{PREFIX[species]}{k}") for species in species_list for k in range(1, 5)]

    def row(name):
        species, short = name
        g = f"{assets}/creatures/{species}/{short}.json"
        info = flyer_json(flyer, "info", g)
        with tempfile.TemporaryDirectory() as tmp:
            sim = flyer_json(flyer, "simulate", g, "--seconds", "45", "--out", f"{tmp}/f.rec")
            st = flyer_json(flyer, "strouhal", f"{tmp}/f.rec")
            level = flyer_json(flyer, "simulate", g, "--seconds", "120")
            banked = flyer_json(flyer, "simulate", g, "--seconds", "120", "--launch-bank", "2")
            subprocess.run([flyer, "disturb", g, "--roll", "--torque", "100", "--no-render",
                            "--out", f"{tmp}/roll"], capture_output=True, text=True, check=True)
            roll = json.load(open(f"{tmp}/roll/roll_100Nm/metrics.json"))
        return (f"| {short} | {info['mass_kg']:.3f} | {info['wing_loading_g_cm2']:.3f} | "
                f"{info['frequency_hz']:.2f} | {sim['speed_ratio']:.2f} | {st['st']:.3f} | "
                f"{ends(level, 'completed')} | {ends(banked, 'flies the 120 s')} | {roll_cell(roll)} |")

    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        rows += pool.map(row, names)
    return rows


SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def degrees(x):
    """A roll angle as the lateral table writes it: two figures from 0.1 deg, else one figure
    and a power of ten (5·10⁻³°)."""
    if x >= 0.1:
        return f"{x:.2g}°"
    if x == 0:
        return "0°"
    mantissa, exponent = f"{x:.0e}".split("e")
    return f"{mantissa}·10{str(int(exponent)).translate(SUPERSCRIPT)}°"


def largest_roll(csv_path):
    return max(abs(float(r["roll_deg"])) for r in csv.DictReader(open(csv_path)))


def lateral_table(flyer, assets, species_list):
    names = [(species, f"{PREFIX[species]}{k}") for species in species_list for k in range(1, 5)]

    def row(name):
        species, short = name
        g = f"{assets}/creatures/{species}/{short}.json"
        with tempfile.TemporaryDirectory() as tmp:
            level = flyer_json(flyer, "simulate", g, "--seconds", "120", "--csv", f"{tmp}/level.csv")
            nudged = flyer_json(flyer, "simulate", g, "--seconds", "120", "--impulse",
                                "torque:200:1:0.01,0,0:body", "--csv", f"{tmp}/nudged.csv")
            banked = flyer_json(flyer, "simulate", g, "--seconds", "120", "--launch-bank", "2")
            long = flyer_json(flyer, "simulate", g, "--seconds", "300")
            rolls = largest_roll(f"{tmp}/level.csv"), largest_roll(f"{tmp}/nudged.csv")

        def end(sim, flew):
            if sim["end_reason"] == "completed":
                return flew
            return f"{'crash' if sim['end_reason'] == 'crashed' else sim['end_reason']} at {sim['flight_time_s']:.1f} s"

        after = end(nudged, "flies the 120 s")
        after += (", largest roll " if nudged["end_reason"] == "completed" else " (largest roll ") + \
            degrees(rolls[1]) + ("" if nudged["end_reason"] == "completed" else ")")
        return (f"| {short} | {degrees(rolls[0])} | {after} | {end(banked, 'flies the 120 s')} | "
                f"{end(long, '300 s, %.1f m up' % long['altitude_end_m'])} |")

    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        return list(pool.map(row, names))


def committed_table(path, marker="table2"):
    """The lines between <!-- MARKER begin --> and <!-- MARKER end --> of a Markdown file."""
    lines = open(path, encoding="utf-8").read().split("\n")
    begin, end = lines.index(f"<!-- {marker} begin -->"), lines.index(f"<!-- {marker} end -->")
    return lines[begin + 1:end]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--flyer", default="build/apps/flyer/flyer")
    ap.add_argument("--assets", default="assets")
    ap.add_argument("--run", action="append", default=[], help="SPECIES=RUN_DIR")
    ap.add_argument("--species", action="append", choices=sorted(PREFIX), help="shipped creatures' species")
    ap.add_argument("--summary", action="store_true",
                    help="the summary table (120 s, banked and roll flights) instead of Table 2")
    ap.add_argument("--lateral", action="store_true",
                    help="the lateral-stability table's rows (120 s rolled and banked, 300 s) instead of Table 2")
    ap.add_argument("--check", metavar="MARKDOWN",
                    help="compare the creature table with the one between MARKDOWN's table2 (or summary) "
                         "markers; exit 1 if they differ")
    ap.add_argument("--qualify-json", metavar="JSON",
                    help="take the 45 s flights from this flyer qualify --json output of the shipped creatures "
                         "instead of flying them")
    a = ap.parse_args()
    runs = [r.split("=", 1) for r in a.run]
    for species, run in runs:
        run_section(species, run)
    species = a.species or [s for s, _ in runs] or ["small", "medium", "heavy"]
    if (a.summary or a.lateral) and a.qualify_json:
        ap.error("--qualify-json: Table 2's flights; --summary and --lateral fly their own")
    if a.summary and a.lateral:
        ap.error("--summary and --lateral: one table at a time")
    if a.lateral:
        rows = lateral_table(a.flyer, a.assets, species)
        if a.check:
            held = set(open(a.check, encoding="utf-8").read().split("\n"))
            missing = [r for r in rows if r not in held]
            for r in missing:
                print(f"results_tables: not in {a.check}: {r}")
            if not missing:
                print(f"results_tables: {a.check} holds the {len(rows)} lateral rows flyer prints")
            return 1 if missing else 0
        print("\n".join(rows))
        return 0
    marker = "summary" if a.summary else "table2"
    if a.summary:
        table = summary_table(a.flyer, a.assets, species)
    else:
        table = creature_table(a.flyer, a.assets, species,
                               qualify_flights(a.qualify_json) if a.qualify_json else None)
    if a.check:
        committed = committed_table(a.check, marker)
        if committed != table:
            print(f"results_tables: the creature table of {a.check} is not what flyer prints today:")
            sys.stdout.writelines(line + "\n" for line in difflib.unified_diff(
                committed, table, "committed", "flyer today", lineterm=""))
            return 1
        print(f"results_tables: {a.check}'s creature table is what flyer prints ({len(table) - 2} creatures)")
        return 0
    print("\n".join(table) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

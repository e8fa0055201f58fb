#!/usr/bin/env bash
# The cost of converged flights: each species' final population of the short converged runs
# (docs/results/converged-short) evaluated for 45 s at the bare species step, at issue 10's
# explicit default and at the corrected default, in one run; writes the "substeps" section of
# docs/PERFORMANCE.md.
# Pause long runs of your own first (kill -STOP PID; kill -CONT PID after).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${FLYER_BUILD_DIR:-build}"
cmake --build "$build" --target bench_substeps -j "$(nproc)" >/dev/null
results=$(mktemp)
for sp in small medium heavy; do
  "$build/bench/bench_substeps" "docs/results/converged-short/$sp" 2 >>"$results"
done
python3 - "$results" "$(bench/machine.sh)" "$(git rev-parse --short HEAD)" <<'PY' | python3 bench/perf_doc.py substeps docs/PERFORMANCE.md
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
print("## Converged flights: the cost of sub-steps\n")
print(f"Machine: {sys.argv[2]}; commit {sys.argv[3]}. `bench/substeps_bench.sh`: the final")
print("populations (36 creatures a species) of the short converged runs of docs/RESULTS.md,")
print("each evaluated for 45 s with no early termination on 2 threads, the best of two passes,")
print("three ways in one run: *bare* is one sub-step with the Euler servo and the explicit step")
print("(the first runs' physics), *explicit* issue 10's default (the exact servo, the explicit")
print("step at its automatic sub-steps), *default* the corrected step at its automatic")
print("sub-steps (flown again at twice them on a blow-up). The same genomes fly for different")
print("times under each, so the cost is compared per simulated second.\n")
print("| species | mean sub-steps: explicit | default | simulated s per s: bare | explicit | default | cost against bare: explicit | default | default's cost / explicit's |")
print("|---|---|---|---|---|---|---|---|---|")
sim = lambda r, w: r[w + "_evals_per_s"] * r[w + "_mean_flight_s"]
for r in rows:
    b, e, d = sim(r, "bare"), sim(r, "explicit"), sim(r, "default")
    print(f"| {r['species']} | {r['explicit_mean_substeps']:.1f} | {r['default_mean_substeps']:.1f} | "
          f"{b:.0f} | {e:.1f} | {d:.1f} | {b / e:.1f}x | {b / d:.1f}x | {e / d:.2f} |")
print("\nThe article's setting (400 creatures, 200 generations of 200 matings: 40,400")
print("evaluations of up to 45 s) on this machine, 2 threads, once every creature flies the")
print("whole 45 s (the upper bound; the runs' early generations crash sooner):\n")
print("| species | explicit (h) | default (h) |")
print("|---|---|---|")
for r in rows:
    e, d = sim(r, "explicit"), sim(r, "default")
    print(f"| {r['species']} | {40400 * 45.0 / e / 3600:.1f} | {40400 * 45.0 / d / 3600:.1f} |")
PY
rm -f "$results"

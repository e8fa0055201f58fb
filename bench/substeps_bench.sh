#!/usr/bin/env bash
# The cost of converged flights (issue 10): each species' final population of the short
# converged runs (docs/results/converged-short) evaluated for 45 s at the bare species step with
# the Euler servo and at the default; writes the "substeps" section of docs/PERFORMANCE.md.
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
python3 - "$results" "$(bench/machine.sh)" <<'PY' | python3 bench/perf_doc.py substeps docs/PERFORMANCE.md
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
print("## Converged flights: the cost of sub-steps (issue 10)\n")
print(f"Machine: {sys.argv[2]}. `bench/substeps_bench.sh`: the final populations (36 creatures)")
print("of the short converged runs of docs/RESULTS.md, each evaluated for 45 s with no early")
print("termination on 2 threads, the best of two passes; *bare* is one sub-step with the Euler")
print("servo (the first runs' physics), *default* the exact servo at the automatic sub-steps.")
print("The same genomes fly for different times under the two, so the cost is compared per")
print("simulated second.\n")
print("| species | mean sub-steps | bare: evals/s | mean flight (s) | default: evals/s | mean flight (s) | simulated s per s, bare | default | cost ratio |")
print("|---|---|---|---|---|---|---|---|---|")
for r in rows:
    b = r["bare_evals_per_s"] * r["bare_mean_flight_s"]
    d = r["default_evals_per_s"] * r["default_mean_flight_s"]
    print(f"| {r['species']} | {r['mean_substeps']:.1f} | {r['bare_evals_per_s']:.1f} | "
          f"{r['bare_mean_flight_s']:.2f} | {r['default_evals_per_s']:.2f} | "
          f"{r['default_mean_flight_s']:.2f} | {b:.0f} | {d:.1f} | {b / d:.1f}x |")
print("\nThe article's setting (400 creatures, 200 generations of 200 matings: 40,400")
print("evaluations of up to 45 s) at the default on this machine, 2 threads:\n")
for r in rows:
    d = r["default_evals_per_s"] * r["default_mean_flight_s"]
    low = 40400 / r["default_evals_per_s"] / 3600
    high = 40400 * 45.0 / d / 3600
    print(f"- {r['species']}: {low:.1f} h if flights stay as short as this population's "
          f"({r['default_mean_flight_s']:.1f} s on average), {high:.1f} h once every creature "
          f"flies the whole 45 s.")
print("\nThe 1 h per species we aimed for is out of reach with converged physics on two cores:")
print("the sub-steps multiply the cost by the ratios above. Early termination (the reproduction")
print("issue) and MPI ranks (docs/CLUSTER.md) are the ways to buy it back.")
PY
rm -f "$results"

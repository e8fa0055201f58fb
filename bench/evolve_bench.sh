#!/usr/bin/env bash
# Evaluations per second on 1 and 2 threads for each species, the GA's bookkeeping share, and
# one generation of the article's setting; writes the "evolve" section of docs/PERFORMANCE.md.
#   bench/evolve_bench.sh RUN_DIR...   (run directories of flyer evolve, one per species)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${FLYER_BUILD_DIR:-build}"
cmake --build "$build" --target bench_evolve -j "$(nproc)" >/dev/null
results=$(mktemp)
for run in "$@"; do
  for threads in 1 2; do
    "$build/bench/bench_evolve" "$run" "$threads" 100 >>"$results"
  done
done
python3 - "$results" "$(bench/machine.sh)" <<'PY' | python3 bench/perf_doc.py evolve docs/PERFORMANCE.md
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
by = {(r["species"], r["threads"]): r for r in rows}
species = [s for s in ("small", "medium", "heavy") if (s, 1) in by]
print("## Evolution (issue 3)\n")
n = rows[0]["evals"]
print(f"Machine: {sys.argv[2]}. `bench/evolve_bench.sh` on the runs of docs/RESULTS.md: {n}")
print("evaluations (flights of up to 45 s, no early termination; the best of three passes) of")
print("each run's final population, then one breeding generation (50 matings) split into")
print("evaluation and the GA's own work, then one generation of the article's setting (a 20 x 20")
print("grid of the same creatures, 200 matings). Threads take one evaluation at a time; a batch")
print("still ends with its slowest flight, so the fewer evaluations a batch has, the more the")
print("second thread idles at its end.\n")
print("| species | generation | mean flight (s) | evals/s, 1 thread | evals/s, 2 threads | 2 threads / 1 | GA bookkeeping | article generation (s) |")
print("|---|---|---|---|---|---|---|---|")
for s in species:
    a, b = by[(s, 1)], by[(s, 2)]
    print(f"| {s} | {a['generation']} | {a['mean_flight_s']:.1f} | {a['evals_per_s']:.2f} | "
          f"{b['evals_per_s']:.2f} | {b['evals_per_s'] / a['evals_per_s']:.2f}x | "
          f"{100 * b['bookkeeping_fraction']:.3f}% | {b['article_generation_s']:.1f} |")
print()
total = 0.0
for s in species:
    g = by[(s, 2)]["article_generation_s"]
    total += 200 * g
    print(f"- {s}: 400 individuals x 200 generations at the measured {g:.1f} s per generation "
          f"(2 threads): about **{200 * g / 3600:.1f} h**.")
print(f"- All three species one after the other: about **{total / 3600:.1f} h** on this machine.")
print("  Early generations are cheaper (random creatures fall in seconds), so this is an upper")
print("  bound once flights last the whole 45 s.")
PY
rm -f "$results"
sed -n '/<!-- evolve begin -->/,/<!-- evolve end -->/p' docs/PERFORMANCE.md

#!/usr/bin/env bash
# Microseconds per simulation step of every shipped creature, full step against a bare ODE
# skeleton; writes the table into docs/PERFORMANCE.md.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${FLYER_BUILD_DIR:-build}"
cmake --build "$build" --target bench_step -j "$(nproc)" >/dev/null
json=$(mktemp)
"$build/bench/bench_step" --benchmark_format=json --benchmark_min_time=0.5 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$json"
python3 - "$json" "$(bench/machine.sh)" <<'PY' | python3 bench/perf_doc.py step docs/PERFORMANCE.md
import json, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]
        if b.get("aggregate_name") == "median"}
print("## Simulation step (issue 2)\n")
print(f"Machine: {sys.argv[2]}. `bench/step_bench.sh` (Google Benchmark, median of 3).\n")
print("Full step: controllers with the exact servo, 4 aerodynamic patches per membrane and")
print("tail, body drag, joint feedback torques, end checks, at the default sub-steps; its time")
print("per physics step is the recorded step's divided by the sub-steps. Bare: the same ODE")
print("bodies and joints with motors holding, one `dWorldStep`. Target: full / bare <= 1.25.\n")
print("| creature | bodies | DOFs | sub-steps | full (us/recorded step) | full (us/physics step) | bare (us/step) | full / bare |")
print("|---|---|---|---|---|---|---|---|")
def per_physics(f):
    return f["real_time"] / f["substeps"]
for species in ("small", "medium", "heavy"):
    for name in ("flapper", "glider"):
        f = runs[f"full/{species}/{name}"]; b = runs[f"bare/{species}/{name}"]
        print(f"| {species} {name} | {f['bodies']:.0f} | {f['dofs']:.0f} | {f['substeps']:.0f} | "
              f"{f['real_time']:.1f} | {per_physics(f):.1f} | {b['real_time']:.1f} | "
              f"{per_physics(f) / b['real_time']:.3f} |")
over = [k.split("/", 1)[1].replace("/", " ") for k in runs if k.startswith("full/")
        and per_physics(runs[k]) / runs["bare/" + k.split("/", 1)[1]]["real_time"] > 1.25]
if over:
    print(f"\nOver the target: {', '.join(over)}. Repeated runs of this script move the ratios by")
    print("about 0.02. The creatures with 9 bodies have the cheapest ODE step (about 12 us), so")
    print("their aerodynamic patches weigh most: `perf` on the medium flapper's full step puts")
    print("atan2 (the angle of attack) at 6% and the patch and triangle force code at 9%. A cheaper")
    print("angle would change every flight's bits, and with them the shipped evolved creatures.")
PY
rm -f "$json"
sed -n '/<!-- step begin -->/,/<!-- step end -->/p' docs/PERFORMANCE.md

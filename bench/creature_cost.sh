#!/usr/bin/env bash
# The cost of one creature's flight per simulated second, three ways (bare: one sub-step, the
# Euler servo and the explicit step; explicit: issue 10's default; corrected: the default),
# gravity off so that nothing crashes: the best of three `flyer simulate` runs of 60 s minus
# the best of three of 10 s, over 50 s, which leaves the start-up out. Prints Markdown.
#   bench/creature_cost.sh [GENOME...]   (default: the shipped S1, M1 and H1)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
export FLYER_ASSETS="$root/assets"
flyer="${FLYER_BUILD_DIR:-build}/apps/flyer/flyer"
[ $# -gt 0 ] || set -- assets/creatures/small/S1.json assets/creatures/medium/M1.json \
  assets/creatures/heavy/H1.json
best_of_three() {
  local best=""
  for _ in 1 2 3; do
    local t0 t1
    t0=$(date +%s.%N)
    "$flyer" simulate "$@" --no-gravity >/dev/null
    t1=$(date +%s.%N)
    best=$(python3 -c "print(min(float('${best:-inf}'), $t1 - $t0))")
  done
  echo "$best"
}
echo "| creature | bare (ms per simulated s) | explicit | corrected | explicit / bare | corrected / bare | corrected / explicit |"
echo "|---|---|---|---|---|---|---|"
for g in "$@"; do
  costs=()
  for opts in "--substeps 1 --servo euler --integrator explicit" "--integrator explicit" ""; do
    # shellcheck disable=SC2086
    short=$(best_of_three "$g" --seconds 10 $opts)
    # shellcheck disable=SC2086
    long=$(best_of_three "$g" --seconds 60 $opts)
    costs+=("$(python3 -c "print(($long - $short) / 50 * 1000)")")
  done
  python3 -c "
b, e, c = ${costs[0]}, ${costs[1]}, ${costs[2]}
print(f'| $(basename "$g" .json) | {b:.2f} | {e:.1f} | {c:.1f} | {e / b:.1f}x | {c / b:.1f}x | {c / e:.2f} |')"
done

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
[ $# -gt 0 ] || set -- tests/data/genomes/level_bred_S1.json assets/creatures/medium/M1.json \
  assets/creatures/heavy/H1.json
# best_of_three GENOME OPTIONS...: the shortest wall time of three flights, or "ends: REASON"
# when the flight does not fly its seconds (a flight that blows up early costs nothing to
# compare: the bare step does that to creatures bred at the converged one).
best_of_three() {
  local best=""
  for _ in 1 2 3; do
    local t0 t1 out
    t0=$(date +%s.%N)
    out=$("$flyer" simulate "$@" --no-gravity)
    t1=$(date +%s.%N)
    if ! head -1 <<<"$out" | grep -q "completed after"; then
      echo "ends: $(head -1 <<<"$out" | sed -E 's/^[^:]*: ([a-z]+) after ([0-9.]+) s.*/\1 at \2 s/')"
      return
    fi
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
    case "$short $long" in
      *ends:*) costs+=("'$(sed 's/.*ends: //' <<<"$short $long" | head -1)'") ;;
      *) costs+=("$(python3 -c "print(($long - $short) / 50 * 1000)")") ;;
    esac
  done
  python3 -c "
b, e, c = ${costs[0]}, ${costs[1]}, ${costs[2]}
cell = lambda x, f: x if isinstance(x, str) else format(x, f)
ratio = lambda x, y: '–' if isinstance(x, str) or isinstance(y, str) else f'{x / y:.1f}x'
print(f'| $(basename "$g" .json) | {cell(b, \".2f\")} | {cell(e, \".1f\")} | {cell(c, \".1f\")} | '
      f'{ratio(e, b)} | {ratio(c, b)} | ' + ('–' if isinstance(c, str) or isinstance(e, str) else f'{c / e:.2f}') + ' |')"
done

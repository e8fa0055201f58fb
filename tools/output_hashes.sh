#!/usr/bin/env bash
# Prints the hashes that a pure restructuring must leave unchanged (issue 12): the shipped
# creatures' 45 s recordings, a seeded run's stats.csv (without wall_s) and hall of fame,
# a still per camera of the golden flight, and the golden images themselves.
# Usage: tools/output_hashes.sh [FLYER_BINARY]   (default build/apps/flyer/flyer)
set -euo pipefail
cd "$(dirname "$0")/.."
flyer=${1:-build/apps/flyer/flyer}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for g in assets/creatures/*/*.json; do
  name=$(basename "$(dirname "$g")")_$(basename "$g" .json)
  "$flyer" simulate "$g" --seconds 45 --out "$work/$name.rec" >/dev/null
done
echo "recordings  $(cat "$work"/*.rec | sha256sum | cut -c1-16)  ($(ls "$work"/*.rec | wc -l) flights)"

"$flyer" evolve --species small --population 25 --grid 5x5 --generations 4 --eval-seconds 4 \
  --seed 7 --threads 2 --out "$work/run" >/dev/null
# wall_s is the one column that measures the machine, not the run.
col=$(head -1 "$work/run/stats.csv" | tr ',' '\n' | grep -nx wall_s | cut -d: -f1)
echo "stats.csv   $(cut -d, -f"$col" --complement "$work/run/stats.csv" | sha256sum | cut -c1-16)"
echo "hall        $(sha256sum < "$work/run/hall_of_fame.json" | cut -c1-16)"
echo "config      $(sha256sum < "$work/run/config.json" | cut -c1-16)"

for cam in chase side top front fixed; do
  "$flyer" render tests/data/golden_flight.rec --camera "$cam" --still "$work/$cam.png" --at 1.0 \
    >/dev/null
done
echo "stills      $(cat "$work"/{chase,side,top,front,fixed}.png | sha256sum | cut -c1-16)"
echo "goldens     $(cat tests/golden/*.png | sha256sum | cut -c1-16)"

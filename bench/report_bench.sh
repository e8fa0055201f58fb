#!/usr/bin/env bash
# flyer report's cost (issue 15); writes the "report" section of docs/PERFORMANCE.md: a report
# of three runs (one a species, 4 creatures each) built once, then its pages and charts built
# again with the movies already rendered, and re-run with nothing changed; its size on disk;
# the viewer's data for 45 s of flight (S1 without gravity, so that it flies the whole 45 s,
# and the first runs' M1, tests/data) and its frame rate in headless Chromium (SwiftShader).
# Pause other work first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${FLYER_BUILD_DIR:-build}"
flyer="$build/apps/flyer/flyer"
cmake --build "$build" --target flyer -j "$(nproc)" >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
seed=1
for species in small medium heavy; do
  "$flyer" evolve --species "$species" --population 36 --generations 4 --eval-seconds 6 \
    --seed $((seed++)) --threads 2 --out "$work/$species" >/dev/null 2>&1
done
runs=("$work/small" "$work/medium" "$work/heavy")
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
first=$(seconds "$flyer" report --runs "${runs[@]}" --out "$work/rep" --top 4 --threads 2)
rm -rf "$work/rep"/*.html "$work/rep/charts"
pages=$(seconds "$flyer" report --runs "${runs[@]}" --out "$work/rep" --top 4 --threads 2)
again=$(seconds "$flyer" report --runs "${runs[@]}" --out "$work/rep" --top 4 --threads 2)
size=$(du -sb "$work/rep" | cut -f1)
media=$(du -sb "$work/rep/media" | cut -f1)
creatures=$(ls "$work/rep"/creature-*.html | wc -l)
"$flyer" simulate tests/data/genomes/first_runs_S1.json --seconds 45 --no-gravity --out "$work/s1.rec" >/dev/null
"$flyer" simulate tests/data/genomes/first_runs_M1.json --seconds 45 --out "$work/m1.rec" >/dev/null
s1=$("$flyer" export "$work/s1.rec" --viewer "$work/s1.js" | sed -E 's/.*: ([0-9]+) bytes for ([0-9.]+) s.*/\1 \2/')
m1=$("$flyer" export "$work/m1.rec" --viewer "$work/m1.js" | sed -E 's/.*: ([0-9]+) bytes for ([0-9.]+) s.*/\1 \2/')
node tests/cli/report_check.js tools/npm/node_modules "$work/rep" --fps >"$work/check.json"
python3 - "$(bench/machine.sh)" "$first" "$pages" "$again" "$size" "$media" "$creatures" "$s1" "$m1" "$work/check.json" <<'PY' | python3 bench/perf_doc.py report docs/PERFORMANCE.md
import json, statistics, sys
machine, first, pages, again, size, media, creatures, s1, m1, check = sys.argv[1:]
fps = [p["viewer"]["fps"] for p in json.load(open(check))["pages"].values() if p.get("viewer")]
s1b, s1s = s1.split(); m1b, m1s = m1.split()
print("## Report: build time, size, viewer data and frame rate (issue 15)\n")
print(f"Machine: {machine}. `bench/report_bench.sh`: three runs (small, medium, heavy; population")
print(f"36, 4 generations), {creatures} creatures (top 4 each), 10 s movies at 1280x720.\n")
print("| | |\n|---|---|")
print(f"| first build (flights, convergence and disturbance flights, movies, stills, strips, viewer data, charts, pages) | {float(first):.1f} s |")
print(f"| pages and charts again, movies already rendered | {float(pages):.1f} s |")
print(f"| re-run with nothing changed | {float(again):.1f} s |")
print(f"| size on disk | {int(size) / 1e6:.1f} MB ({int(media) / 1e6:.1f} MB of it media/) |")
print(f"| viewer data, the first runs' S1 (17 bodies; tests/data), {float(s1s):.0f} s of flight (no gravity) | {int(s1b) / 1e6:.2f} MB |")
print(f"| viewer data, the first runs' M1 (11 bodies; tests/data), {float(m1s):.0f} s of flight | {int(m1b) / 1e6:.2f} MB |")
print(f"| viewer frame rate, headless Chromium (SwiftShader), median of {len(fps)} pages | {statistics.median(fps):.0f} frames/s |")
print("\nTarget: the viewer's data under 2 MB for 45 s of flight.")
PY
sed -n '/<!-- report begin -->/,/<!-- report end -->/p' docs/PERFORMANCE.md

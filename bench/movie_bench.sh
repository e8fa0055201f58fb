#!/usr/bin/env bash
# The movie features' cost (issue 14); writes the "movies" section of docs/PERFORMANCE.md:
# 720p end to end (default FXAA) with the shadow on and off in the same run, against a bare
# OSMesa floor (bench_movie: 8,000 shaded triangles at 720p, no AA, no encoding), and a
# four-tile 1080p montage. Pause other work on the machine first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${FLYER_BUILD_DIR:-build}"
cmake --build "$build" --target bench_movie flyer -j "$(nproc)" >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/apps/flyer/flyer" simulate assets/creatures/medium/flapper.json --seconds 12 \
  --out "$work/m.rec" >/dev/null
frames="${1:-300}"
"$build/bench/bench_movie" "$work/m.rec" "$frames" >"$work/r.json"
python3 - "$work/r.json" "$(bench/machine.sh)" <<'PY' | python3 bench/perf_doc.py movies docs/PERFORMANCE.md
import json, sys
r = json.load(open(sys.argv[1]))
on, off, floor = r["shadow_on_fps"], r["shadow_off_fps"], r["floor_fps"]
print("## Movies: light, shadow and montage (issue 14)\n")
print(f"Machine: {sys.argv[2]}. `bench/movie_bench.sh` ({r['frames']} frames each, the medium")
print("flapper, chase camera, trails and text line; best of three alternated runs).\n")
print("| 1280x720, FXAA, H.264 end to end | frames/s |")
print("|---|---|")
print(f"| shadow on (the default) | {on:.1f} |")
print(f"| shadow off | {off:.1f} |")
print(f"| bare OSMesa floor: 8,000 Lambert triangles drawn and read back, no AA, no encoding | {floor:.1f} |")
print(f"\nThe shadow costs **{100 * (1 - on / off):.1f}%** (target: at most 10%); end to end runs at")
print(f"**{on / floor:.2f}** of the floor (target: at least 0.5).")
print(f"A montage of four tiles at 1920x1080: **{r['montage_1080p_4_fps']:.1f}** frames/s.")
PY
sed -n '/<!-- movies begin -->/,/<!-- movies end -->/p' docs/PERFORMANCE.md

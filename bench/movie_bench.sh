#!/usr/bin/env bash
# The movie features' cost (issue 14); writes the "movies" section of docs/PERFORMANCE.md:
# 720p end to end (default FXAA) with the shadow on and off in the same run, against a bare
# OSMesa floor (bench_movie: 8,000 shaded triangles at 720p, no AA, no encoding; creature-sized
# and filling the frame), and a four-tile 1080p montage. Pause other work on the machine first.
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
on, off, floor, filled = r["shadow_on_fps"], r["shadow_off_fps"], r["floor_fps"], r["floor_filled_fps"]
print("## Movies: light, shadow and montage (issue 14)\n")
print(f"Machine: {sys.argv[2]}. `bench/movie_bench.sh` ({r['frames']} frames each, the medium")
print("flapper, chase camera, trails and text line; best of three alternated runs).\n")
print("| 1280x720 | frames/s |")
print("|---|---|")
print(f"| FXAA, H.264, end to end, shadow on (the default) | {on:.1f} |")
print(f"| FXAA, H.264, end to end, shadow off | {off:.1f} |")
print(f"| bare OSMesa floor, 8,000 Lambert triangles a third of the image high "
      f"({100 * r['floor_covered']:.1f}% of the pixels shaded), read back, no AA, no encoding | {floor:.1f} |")
print(f"| the same floor, the mesh filling the frame ({100 * r['floor_filled_covered']:.0f}% shaded, "
      f"as a movie frame's ground and sky are) | {filled:.1f} |")
print(f"\nThe shadow costs **{100 * (1 - on / off):.1f}%** (target: at most 10%). End to end runs at")
print(f"**{on / floor:.2f}** of the creature-sized floor and **{on / filled:.2f}** of the filled one")
print("(target: at least 0.5 of the full-frame floor, every pixel shaded as in a movie frame).")
print(f"A montage of four tiles at 1920x1080: **{r['montage_1080p_4_fps']:.1f}** frames/s.")
PY
sed -n '/<!-- movies begin -->/,/<!-- movies end -->/p' docs/PERFORMANCE.md

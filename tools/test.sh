#!/usr/bin/env bash
# Installs what is missing, builds flyer and runs every test through CTest, then the demo on
# its small default, checking that its outputs exist.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
tools/bootstrap.sh
build="${FLYER_BUILD_DIR:-build}"
jobs="$(nproc)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$jobs"
ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"

echo "== tools/demo.sh"
FLYER_BUILD_DIR="$build" tools/demo.sh >"$build/demo.log" 2>&1 || { cat "$build/demo.log"; exit 1; }
for f in medium-flapper.rec medium-flapper.csv run/stats.csv run/checkpoint.json best1.json \
         best.mp4 best.png best_strip.png table.md table.csv; do
  [ -s "out/demo/$f" ] || { echo "demo output out/demo/$f is missing"; cat "$build/demo.log"; exit 1; }
done
echo "demo outputs in out/demo/: ok"

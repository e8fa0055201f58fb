#!/usr/bin/env bash
# How long flyer takes to start, and what it loads (the "startup" section of
# docs/PERFORMANCE.md): the libraries it needs at start (ldd), the wall time of `flyer
# --version` and of `flyer validate` on M1 (median of 30), and of one 320x240 still of a 1 s
# flight (median of 5: Mesa and LLVM loaded, a context made, one frame drawn). For this build,
# then for each other flyer given (an older build, say), so that they compare on one machine.
#   bench/startup_bench.sh [OTHER_FLYER...]
# Pause other work first.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${FLYER_BUILD_DIR:-build}"
cmake --build "$build" --target flyer -j "$(nproc)" >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
genome=assets/creatures/medium/M1.json
"$build/apps/flyer/flyer" simulate "$genome" --seconds 1 --out "$work/m1.rec" >/dev/null

# median_ms N CMD...: the median wall time of N runs of CMD, in milliseconds.
median_ms() {
  local n="$1" i t0 t1
  shift
  for ((i = 0; i < n; i++)); do
    t0=$(date +%s%N)
    "$@" >/dev/null 2>&1
    t1=$(date +%s%N)
    echo $(((t1 - t0) / 1000))
  done | sort -n | awk '{v[NR] = $1} END {printf "%.1f", (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) / 1000}'
}

rows=()
for flyer in "$build/apps/flyer/flyer" "$@"; do
  version=$("$flyer" --version | sed -E 's/.*\(git ([^)]*)\).*/\1/')
  libraries=$(ldd "$flyer" | wc -l)
  start=$(median_ms 30 "$flyer" --version)
  validate=$(median_ms 30 "$flyer" validate "$genome")
  still=$(median_ms 5 "$flyer" render "$work/m1.rec" --still "$work/still.png" --at 0.5 \
    --width 320 --height 240)
  rows+=("| $version | $libraries | $start | $validate | $still |")
done
{
  echo "## Start-up: what a command loads"
  echo
  echo "Machine: $(bench/machine.sh). \`bench/startup_bench.sh\`: the libraries \`flyer\` needs at"
  echo "start (\`ldd\`), the median wall time of 30 runs of \`flyer --version\` and of \`flyer validate\`"
  echo "on M1, and of 5 runs of one 320x240 still of a 1 s flight (\`flyer render --still\`)."
  echo
  echo "| build | libraries at start | \`--version\` (ms) | \`validate\` (ms) | a still (ms) |"
  echo "|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "Mesa with LLVM and libav (FFmpeg, with its codecs' libraries) are loaded when a command"
  echo "first draws or writes or reads a movie (\`render/gl/gl_context.cpp\`,"
  echo "\`render/video/libav.cpp\`), so a command that only flies or reads files does not pay for them."
} | python3 bench/perf_doc.py startup docs/PERFORMANCE.md
sed -n '/<!-- startup begin -->/,/<!-- startup end -->/p' docs/PERFORMANCE.md

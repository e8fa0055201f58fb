#!/usr/bin/env bash
# tools/fuzz.sh [SECONDS] [TARGET...]
#
# Runs each libFuzzer target of fuzz/ (every reader of user input) for SECONDS (default 60),
# two at a time, and prints executions and crashes per target. The targets come from the
# address+undefined build (tools/test.sh --sanitize address,undefined builds them; this script
# builds them when they are missing). Corpora start from assets/, tests/data/, fuzz/seeds/ (a
# real run's checkpoint, config, index and recording) and fuzz/regressions/ (inputs that once
# crashed, kept fixed); they grow in build-sanitize-address-undefined/fuzz-corpus/. A crash is
# kept in fuzz-crashes/TARGET/ with the stack in fuzz-crashes/TARGET.log, and fails the script.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seconds="${1:-60}"
[ $# -gt 0 ] && shift
build="${FLYER_FUZZ_BUILD_DIR:-build-sanitize-address-undefined}"
all=($(sed -n 's/^  \([a-z_]*\):.*/\1/p' fuzz/CMakeLists.txt))
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")

missing=()
for t in "${targets[@]}"; do [ -x "$build/fuzz/fuzz_$t" ] || missing+=("fuzz_$t"); done
if [ ${#missing[@]} -gt 0 ]; then
  echo "== tools/fuzz.sh: building ${missing[*]} in $build"
  tools/bootstrap.sh sanitize
  export CMAKE_GENERATOR="${CMAKE_GENERATOR:-Ninja}"  # for a new build folder (bootstrap installs it)
  CXX="$(command -v clang++ || command -v clang++-14)" cmake -S . -B "$build" \
    -DCMAKE_BUILD_TYPE=None -DFLYER_SANITIZE=address,undefined -DFLYER_FUZZ=ON \
    -DFLYER_BENCH=OFF >/dev/null
  cmake --build "$build" -j "$(nproc)" --target "${missing[@]}" >/dev/null
fi

source tools/sanitizers/options.sh
out="$build/fuzz-out"
mkdir -p "$out"
run_one() {
  local t="$1" corpus="$build/fuzz-corpus/$1"
  mkdir -p "$corpus" "fuzz-crashes/$t"
  bash fuzz/inputs.sh "$t" | while read -r f; do cp -f "$f" "$corpus/seed-${f//\//_}"; done
  # Fork mode goes on after a crash and counts them; -max_len fits the largest seed.
  "$build/fuzz/fuzz_$t" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=200000 \
    -artifact_prefix="fuzz-crashes/$t/" "$corpus" >"$out/$t.log" 2>&1 || true
}
echo "== tools/fuzz.sh: ${#targets[@]} targets, $seconds s each, two at a time (logs in $out)"
# A pool of two: the next target starts as soon as either finishes (an odd count no longer
# ends on one core).
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge 2 ]; then
    wait -n
    running=$((running - 1))
  fi
  run_one "$t" &
  running=$((running + 1))
done
wait

printf '%-16s %12s %10s %8s %8s\n' target executions exec/s corpus crashes
failed=0
for t in "${targets[@]}"; do
  # The last status line of fork mode: "#N: cov: C ft: F corp: K exec/s E oom/timeout/crash:
  # A/B/X time: Ts job: J"
  line="$(grep -E '^#[0-9]+: cov:' "$out/$t.log" | tail -n 1 || true)"
  execs="$(sed -E 's/^#([0-9]+):.*/\1/' <<<"$line")"
  rate="$(sed -E 's/.*exec\/s:? ([0-9]+).*/\1/' <<<"$line")"
  corp="$(sed -E 's/.*corp: ([0-9]+).*/\1/' <<<"$line")"
  crashes="$(ls "fuzz-crashes/$t" | grep -c '^crash-\|^leak-' || true)"
  [ -n "$line" ] || { execs="?"; rate="?"; corp="?"; }
  printf '%-16s %12s %10s %8s %8s\n' "$t" "$execs" "$rate" "$corp" "$crashes"
  if [ "$crashes" != 0 ] || [ -z "$line" ]; then
    failed=1
    cp "$out/$t.log" "fuzz-crashes/$t.log"
  fi
done
[ "$failed" = 0 ] || { echo "tools/fuzz.sh: crashes (or a target that did not run): see fuzz-crashes/"; exit 1; }

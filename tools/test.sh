#!/usr/bin/env bash
# tools/test.sh [--sanitize LIST [--fast]] [CTEST ARGS...]
#
# Installs what is missing, builds flyer and runs every test through CTest, then the demo on
# its small default, checking that its outputs exist.
#
# --sanitize address,undefined | thread: instead, a build of its own (build-sanitize-LIST,
# clang, -O1, the fuzz targets too) with those sanitizers on every target of ours,
# and the whole CTest suite run there. --fast builds only the unit tests and the fuzz targets
# and runs the fast unit tests (ctest -L unit): CI's pass, before tools/fuzz.sh 30.
# A sanitizer report fails the test that caused it; tools/sanitizers/ has the commented
# suppressions for what is not ours.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
sanitize=""
fast=0
if [ "${1:-}" = "--sanitize" ]; then
  [ $# -ge 2 ] || { echo "tools/test.sh: --sanitize needs a list: address,undefined or thread" >&2; exit 2; }
  sanitize="$2"
  shift 2
  if [ "${1:-}" = "--fast" ]; then
    fast=1
    shift
  fi
  case "$sanitize" in
    address | undefined | address,undefined | undefined,address | thread) ;;
    *) echo "tools/test.sh: --sanitize: \"$sanitize\" is not address,undefined or thread" >&2; exit 2 ;;
  esac
fi
jobs="$(nproc)"
# A new build folder gets Ninja (tools/bootstrap.sh installs it): its finer-grained ordering
# keeps both cores busy while libraries link (docs/PERFORMANCE.md, "Build"); a folder that
# exists keeps the generator it was made with.
export CMAKE_GENERATOR="${CMAKE_GENERATOR:-Ninja}"
stage() { echo "== tools/test.sh: $*"; }

if [ -n "$sanitize" ]; then
  stage "installing what is missing (Debian packages, with clang)"
  tools/bootstrap.sh sanitize
  build="${FLYER_BUILD_DIR:-build-sanitize-${sanitize//,/-}}"
  stage "configuring $build (clang, -fsanitize=$sanitize)"
  fuzz=ON
  [ "$sanitize" = thread ] && fuzz=OFF  # libFuzzer goes with ASan/UBSan
  CXX="$(command -v clang++ || command -v clang++-14)" cmake -S . -B "$build" \
    -DCMAKE_BUILD_TYPE=None -DFLYER_SANITIZE="$sanitize" -DFLYER_FUZZ=$fuzz \
    -DFLYER_BENCH=OFF >/dev/null
  targets=()
  if [ "$fast" = 1 ]; then  # the unit tests and the fuzz targets only: CI's pass
    targets=(--target flyer_tests)
    [ "$fuzz" = ON ] && targets+=($(sed -n 's/^  \([a-z_]*\):.*/fuzz_\1/p' fuzz/CMakeLists.txt))
  fi
  stage "building $build on $jobs cores ${targets[*]}"
  cmake --build "$build" -j "$jobs" "${targets[@]}"
  source tools/sanitizers/options.sh
  stage "running the tests under -fsanitize=$sanitize"
  if [ "$fast" = 1 ]; then
    ctest --test-dir "$build" --output-on-failure -j "$jobs" -L unit "$@"
  else
    ctest --test-dir "$build" --output-on-failure -j "$jobs" "$@"
  fi
  exit 0
fi

stage "installing what is missing (Debian packages)"
tools/bootstrap.sh
build="${FLYER_BUILD_DIR:-build}"
stage "configuring $build (Release)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
stage "building $build on $jobs cores"
cmake --build "$build" -j "$jobs"
# The fast suite first, then the shipped creatures' full flights (label shipping), each with
# both cores: CTest prints each part's time.
stage "running the fast suite (ctest -LE shipping)"
ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE shipping "$@" | tee "$build/ctest.log"
stage "running the shipped creatures' full flights (ctest -L shipping)"
ctest --test-dir "$build" --output-on-failure -j "$jobs" -L shipping "$@" | tee -a "$build/ctest.log"

# A test that cannot run here skips (exit 77) and says why; one that this machine could have
# run must not skip. Each skipping test names the probe of what it needs.
probe_for() {
  case "$1" in
    cli.test_durability) strace -f -qq -o /dev/null true ;;
    soak.faults) d="$(mktemp -d)" && mount -t tmpfs -o size=64k tmpfs "$d" && umount "$d" && rmdir "$d" ;;
    *) return 0 ;;  # a skip with no probe: nothing says it may skip
  esac
}
skipped=$(sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (Skipped)$/\1/p' "$build/ctest.log")
for t in $skipped; do
  if probe_for "$t" >/dev/null 2>&1; then
    echo "tools/test.sh: $t skipped, but this machine can run it" >&2
    exit 1
  fi
  echo "tools/test.sh: $t skipped: this machine cannot run it (its probe fails)"
done

# The demo end to end with a 10-generation evolution instead of its 50: every stage and output
# is checked; only the run is shorter. FLYER_DEMO_GENERATIONS set by the caller wins.
stage "running tools/demo.sh (${FLYER_DEMO_GENERATIONS:-10} generations; log: $build/demo.log)"
FLYER_DEMO_GENERATIONS="${FLYER_DEMO_GENERATIONS:-10}" FLYER_BUILD_DIR="$build" tools/demo.sh \
  >"$build/demo.log" 2>&1 || { cat "$build/demo.log"; exit 1; }
for f in medium-flapper.rec medium-flapper.csv run/stats.csv run/checkpoint.json best1.json \
         best.mp4 best.png best_strip.png table.md table.csv; do
  [ -s "out/demo/$f" ] || { echo "demo output out/demo/$f is missing"; cat "$build/demo.log"; exit 1; }
done
echo "demo outputs in out/demo/: ok"

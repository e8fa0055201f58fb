#!/usr/bin/env bash
# The build's cost (issue 13: CI under 20 minutes); writes the "build" section of
# docs/PERFORMANCE.md. From empty folders, on every core: the Release build of everything
# (tools/test.sh's) and CI's sanitizer pass (clang ASan+UBSan, the unit tests and the fuzz
# targets, tools/test.sh --sanitize address,undefined --fast), each per file with Makefiles
# against unity batches with Ninja (the defaults since 2026-12-17). Then the two Release
# builds fly the first runs' M1 (tests/data) for 10 s: their recordings must be the same bytes. Pause other work first;
# it takes about 20 minutes on two cores. bench/build_bench.sh release skips the sanitizer pair.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
mode="${1:-all}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
jobs="$(nproc)"
results="$work/results.txt"
: >"$results"

# build NAME GENERATOR UNITY [CMAKE ARGS...] -- [TARGETS...]: wall and CPU seconds of
# configure + build in a new folder $work/NAME.
build() {
  local name="$1" gen="$2" unity="$3"
  shift 3
  local args=() targets=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do args+=("$1"); shift; done
  [ "${1:-}" = -- ] && shift
  for t in "$@"; do targets+=(--target "$t"); done
  echo "build_bench: $name ($gen, unity $unity)" >&2
  local t0 c0 t1 c1
  t0=$(date +%s.%N)
  c0=$(awk '{print $14 + $15 + $16 + $17}' /proc/$$/stat)
  cmake -S . -B "$work/$name" -G "$gen" -DCMAKE_UNITY_BUILD="$unity" "${args[@]}" >/dev/null
  cmake --build "$work/$name" -j "$jobs" "${targets[@]}" >"$work/$name.log" 2>&1 ||
    { tail -30 "$work/$name.log"; exit 1; }
  t1=$(date +%s.%N)
  c1=$(awk '{print $14 + $15 + $16 + $17}' /proc/$$/stat)  # user+sys of us and waited-for children, in ticks
  python3 -c "import os; print('$name', round($t1 - $t0), round(($c1 - $c0) / os.sysconf('SC_CLK_TCK')))" >>"$results"
}

build release-files "Unix Makefiles" OFF -DCMAKE_BUILD_TYPE=Release --
build release-unity Ninja ON -DCMAKE_BUILD_TYPE=Release --
for b in release-files release-unity; do
  "$work/$b/apps/flyer/flyer" simulate tests/data/genomes/first_runs_M1.json --seconds 10 \
    --out "$work/$b.rec" >/dev/null
done
same=no
cmp -s "$work/release-files.rec" "$work/release-unity.rec" && same=yes
if [ "$mode" != release ]; then
  fuzz=($(sed -n 's/^  \([a-z_]*\):.*/fuzz_\1/p' fuzz/CMakeLists.txt))
  clang="$(command -v clang++ || command -v clang++-14)"
  for v in "sanitize-files:Unix Makefiles:OFF" "sanitize-unity:Ninja:ON"; do
    IFS=: read -r name gen unity <<<"$v"
    CXX="$clang" build "$name" "$gen" "$unity" -DCMAKE_BUILD_TYPE=None \
      -DFLYER_SANITIZE=address,undefined -DFLYER_FUZZ=ON -DFLYER_BENCH=OFF -- flyer_tests "${fuzz[@]}"
  done
fi

python3 - "$results" "$(bench/machine.sh)" "$same" "$(md5sum <"$work/release-unity.rec" | cut -c1-12)" \
  <<'PY' | python3 bench/perf_doc.py build docs/PERFORMANCE.md
import sys
rows = {n: (int(w), int(c)) for n, w, c in (l.split() for l in open(sys.argv[1]))}
machine, same, md5 = sys.argv[2:5]
print("## Build: unity batches and Ninja (issue 13)\n")
print(f"Machine: {machine}. `bench/build_bench.sh` (each build from an empty folder, on every core,")
print("configure included; CPU is user + system of the compilers and linkers).\n")
print("| build | per file, Makefiles: wall s (CPU s) | unity, Ninja: wall s (CPU s) | wall saved |")
print("|---|---|---|---|")
for label, a, b in (("Release, everything (tools/test.sh)", "release-files", "release-unity"),
                    ("ASan+UBSan, unit tests and fuzz targets (CI's sanitizer pass)", "sanitize-files", "sanitize-unity")):
    if a in rows and b in rows:
        (wa, ca), (wb, cb) = rows[a], rows[b]
        print(f"| {label} | {wa} ({ca}) | {wb} ({cb}) | {100 * (1 - wb / wa):.0f}% |")
print()
print("Unity batches compile each target's sources a few at a time, so the headers (ODE, Eigen,")
print("nlohmann/json, GoogleTest) are parsed once a batch instead of once a file; Ninja keeps both")
print("cores busy while libraries link. The same bits: the first runs' M1 (tests/data) flown 10 s by both Release builds gives")
print(f"{'the same' if same == 'yes' else '**different**'} recording (md5 {md5}…).")
print("Both are the defaults (CMakeLists.txt, `CMAKE_GENERATOR` in tools/test.sh); a folder made")
print("before keeps its generator, and `-DCMAKE_UNITY_BUILD=OFF` builds file by file, which is")
print("what catches a source that compiles only beside its batch (a missing include).")
PY
sed -n '/<!-- build begin -->/,/<!-- build end -->/p' docs/PERFORMANCE.md

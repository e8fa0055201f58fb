#!/usr/bin/env bash
# tools/reliability.sh [FUZZ_SECONDS]: reruns every figure of docs/RELIABILITY.md, in order:
# each fuzz target for FUZZ_SECONDS (default 600), the whole suite under address+undefined
# and under thread, and the long soak (tests/soak/run.sh --long). Hours on two cores; the
# output is what the document quotes.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
seconds="${1:-600}"
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(date -u +%F)"
echo "== fuzzing, $seconds s per target"
tools/fuzz.sh "$seconds" || true
for s in address,undefined thread; do
  echo "== the whole suite under -fsanitize=$s"
  tools/test.sh --sanitize "$s" 2>&1 | grep -E "tests passed|tests failed|Failed|ERROR: |WARNING: ThreadSanitizer|runtime error" || true
done
echo "== soak, long form"
tests/soak/run.sh --long

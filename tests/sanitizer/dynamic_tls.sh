#!/usr/bin/env bash
# tests/sanitizer/dynamic_tls.sh PROBE LIBRARY: in an AddressSanitizer build, the leak check at
# exit survives a dlopen'd library's thread-local block at page offset 16. clang 14's
# __tls_get_addr interceptor takes such a block for a glibc 2.19 header and reads the two words
# before it as a range to scan (llvm D147459), so the leak check's tracer segfaults ("Tracer
# caught signal 11") after a test has passed; where the heap puts the block decides, so one
# machine always fails and another never does. tools/sanitizers/options.sh, which tools/test.sh
# and this test source, sets intercept_tls_get_addr=0.
# The probe is run with 0, 1, 2, ... earlier allocations until its block lands at offset 16.
set -uo pipefail
probe="$1" library="$2"
source "$(dirname "${BASH_SOURCE[0]}")/../../tools/sanitizers/options.sh"
err="$(mktemp)"
trap 'rm -f "$err"' EXIT
for n in $(seq 0 1023); do
  offset="$("$probe" "$n" "$library" 2>"$err")"
  rc=$?
  if [ $rc -ne 0 ]; then
    echo "FAIL: dtls_probe $n (its block at page offset ${offset:-?}) exited $rc:" >&2
    head -3 "$err" >&2
    exit 1
  fi
  if [ "$offset" = 16 ]; then
    echo "dtls_probe: the block lands at page offset 16 after $n allocations, and the leak check survives"
    exit 0
  fi
done
echo "FAIL: in 1024 runs the probe's block never landed at page offset 16: the test tests nothing" >&2
exit 1

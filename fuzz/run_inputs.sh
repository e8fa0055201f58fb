# run_inputs.sh FUZZ_BINARY TARGET: runs the target once on each of its inputs (fuzz/inputs.sh):
# the seeds and the regressions; fails on the first crash or sanitizer report.
set -euo pipefail
mapfile -t inputs < <(bash fuzz/inputs.sh "$2")
[ ${#inputs[@]} -gt 0 ] || { echo "no inputs for $2"; exit 1; }
"$1" -runs=1 "${inputs[@]}"
echo "$2: ${#inputs[@]} inputs, no crash"

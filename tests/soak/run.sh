#!/usr/bin/env bash
# tests/soak/run.sh [--long] [BUILD_DIR]: the soak and fault runs with their figures. The short
# form is what CTest runs (label soak); --long is the form behind docs/RELIABILITY.md: 20
# kills of an evolution, 5 of a batch render, 10,000 random genomes per species.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
long=0
if [ "${1:-}" = "--long" ]; then long=1; shift; fi
build="${1:-$root/build}"
flyer="$build/apps/flyer/flyer"
if [ "$long" = 1 ]; then kills=20 batch=5 genomes=10000; else kills=5 batch=2 genomes=20; fi
echo "== evolution killed $kills times"
bash "$root/tests/soak/kill_resume.sh" "$flyer" "$root" "$kills" | tail -n 1
echo "== batch render killed $batch times"
bash "$root/tests/soak/batch_kill.sh" "$flyer" "$root" "$batch" | tail -n 1
echo "== full disk and read-only folder"
bash "$root/tests/soak/faults.sh" "$flyer" "$root"
echo "== $genomes random viable genomes per species at the corners of their ranges, 1 s each"
"$build/tests/soak_random_genomes" "$genomes" 1

#!/usr/bin/env bash
# The convergence study of docs/RESULTS.md ("Flights that do not depend on the time step"):
# random viable genomes per species and the shipped creatures, flown before (the bare species
# step with the first runs' Euler servo, against two sub-steps) and after (the default: the
# exact servo at the automatic sub-steps, against twice them). Writes CSVs and prints shares.
#   bench/convergence_study.sh [BUILD_DIR] [GENOMES_PER_SPECIES] [OUT_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
count="${2:-300}"
out="${3:-$root/docs/results/convergence}"
study="${FLYER_STUDY:-$build/bench/convergence_study}"
mkdir -p "$out"
export FLYER_ASSETS="$root/assets"
for sp in small medium heavy; do
  "$study" --species "$sp" --random "$count" --seed 2027 --ladder 1,2 --servo euler --integrator explicit \
    >"$out/random_${sp}_before.csv"
  "$study" --species "$sp" --random "$count" --seed 2027 --ladder 1 --auto >"$out/random_${sp}_after.csv"
done
cd "$root"
"$study" --ladder 1,2 --servo euler --integrator explicit assets/creatures/*/*.json >"$out/shipped_before.csv"
"$study" --ladder 1 --auto assets/creatures/*/*.json >"$out/shipped_after.csv"
python3 - "$out" <<'PY'
import csv, sys, collections
out = sys.argv[1]
def shares(path, pick):
    rows = list(csv.DictReader(open(path)))
    by = collections.defaultdict(dict)
    for r in rows:
        by[r["genome"]][int(r["substeps"])] = r
    ok = n = 0
    subs = []
    for g, d in by.items():
        r = d[pick(d)]
        n += 1
        ok += r["agrees_with_double"] == "yes"
        subs.append(int(r["substeps"]))
    return ok, n, sum(subs) / len(subs), max(subs)
for sp in ["small", "medium", "heavy", "shipped"]:
    pre = f"{out}/random_{sp}" if sp != "shipped" else f"{out}/shipped"
    b = shares(pre + "_before.csv", lambda d: 1)
    a = shares(pre + "_after.csv", lambda d: int(next(iter(d.values()))["auto"]))
    print(f"{sp:8s} before {b[0]}/{b[1]} converged; after {a[0]}/{a[1]} converged, "
          f"sub-steps mean {a[2]:.1f}, max {a[3]}")
PY

#!/usr/bin/env bash
# The step's error budget (docs/RESULTS.md, "The step's error budget"): S1, the level-bred M1
# and H1 flown 45 s at 1, 2, 4 and 8 sub-steps with each term of the step set on its own
# (bench/probe_substeps --terms), against the explicit step at four times its automatic count;
# then random viable genomes per species at each integrator, the share whose flight at n agrees
# with 2n (SPEC section 7). Prints Markdown.
#   bench/error_budget.sh [BUILD_DIR] [GENOMES_PER_SPECIES]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
count="${2:-40}"
cd "$root"
export FLYER_ASSETS="$root/assets"
probe="$build/bench/probe_substeps"
study="$build/bench/convergence_study"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# NAME=GENOME: the level-bred S1, M1 and H1 (tests/data/genomes), which the tables are of.
creatures=(S1=tests/data/genomes/level_bred_S1.json M1=tests/data/genomes/level_bred_M1.json
           H1=tests/data/genomes/level_bred_H1.json)
# name|terms (MIDSTEP,ERP,FINITE,GYROSCOPIC,PROJECT)
terms=("explicit|0,0.2,0,1,0" "forces at mid-step|1,0.2,0,1,0" "ERP 1 (corrected)|0,1.0,0,1,0"
       "finite rotation|0,0.2,1,1,0" "gyroscopic term off|0,0.2,0,0,0"
       "joints projected|0,0.2,0,1,1" "mid-step and ERP 1 (midpoint)|1,1.0,0,1,0")
for entry in "${creatures[@]}"; do
  name="${entry%%=*}" genome="${entry#*=}"
  # The reference: the explicit step at four times its automatic count.
  auto=$("$probe" --integrator explicit --substeps 1 --seconds 0.01 "$genome" |
    sed -n 's/.*auto \([0-9]*\).*/\1/p')
  "$probe" --integrator explicit --substeps $((4 * auto)) "$genome" >"$work/$name.ref" &
  for t in "${terms[@]}"; do
    "$probe" --terms "${t#*|}" --substeps 1,2,4,8 "$genome" >"$work/$name.${t#*|}" &
    while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do sleep 0.2; done
  done
done
wait
for sp in small medium heavy; do
  for i in explicit corrected midpoint; do
    "$study" --species $sp --random "$count" --seed 2027 --ladder 1,2,4,8,16 --integrator $i \
      --threads "$(nproc)" >"$work/random_${sp}_$i.csv"
  done
done
python3 - "$work" "${terms[@]}" <<'PY'
import csv, collections, math, re, sys
work, terms = sys.argv[1], [t.split("|") for t in sys.argv[2:]]
line = re.compile(r"n=(\d+)\s+(\w+)\s+([\d.]+) s\s+speed\s+(-?[\d.]+) m/s\s+altitude\s+(-?[\d.]+) ->\s+(-?[\d.]+) m")
def flights(path):
    return {int(m[1]): (m[2], float(m[3]), float(m[4]), float(m[6]))
            for m in (line.search(l) for l in open(path)) if m}
def cell(f):
    end, t, v, z = f
    return f"{z:.2f} m, {v:.3f} m/s" if end == "completed" else f"{end} at {t:.1f} s"
def slope(fs, i):
    # The log-log slope of |q(n) - q(2n)| over n = 1, 2, 4: the order of convergence.
    pts = [(n, abs(fs[n][i] - fs[2 * n][i])) for n in (1, 2, 4)
           if all(fs[k][0] == "completed" for k in (n, 2 * n))]
    pts = [(math.log(n), math.log(d)) for n, d in pts if d > 0]
    if len(pts) < 2: return "–"
    mx = sum(p[0] for p in pts) / len(pts); my = sum(p[1] for p in pts) / len(pts)
    return f"{-sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts):.2f}"
for c in ["S1", "M1", "H1"]:
    ref = flights(f"{work}/{c}.ref")
    n, r = next(iter(ref.items()))
    print(f"\n{c}, 45 s, end altitude and mean speed (reference: explicit at {n} sub-steps, "
          f"{cell(r)}):\n")
    print("| terms | 1 | 2 | 4 | 8 | order, altitude | order, speed |")
    print("|---|---|---|---|---|---|---|")
    for name, t in terms:
        fs = flights(f"{work}/{c}.{t}")
        print(f"| {name} | " + " | ".join(cell(fs[k]) for k in (1, 2, 4, 8)) +
              f" | {slope(fs, 3)} | {slope(fs, 2)} |")
print(f"\nRandom viable genomes (seed 2027), the share whose flight at n agrees with 2n:\n")
print("| species | integrator | n = 1 | 2 | 4 | 8 |")
print("|---|---|---|---|---|---|")
for sp in ["small", "medium", "heavy"]:
    for i in ["explicit", "corrected", "midpoint"]:
        rows = list(csv.DictReader(open(f"{work}/random_{sp}_{i}.csv")))
        by = collections.defaultdict(dict)
        for row in rows: by[row["genome"]][int(row["substeps"])] = row
        share = lambda n: sum(d[n]["agrees_with_double"] == "yes" for d in by.values()) / len(by)
        print(f"| {sp} ({len(by)}) | {i} | " + " | ".join(f"{100 * share(n):.0f}%" for n in (1, 2, 4, 8)) + " |")
PY

# flyer skeletons: the skeletons of a run's population, commonest first, as docs/RUNS.md counts
# them. On a 5x5 run, the counts must match a count made here from checkpoint.json and add up
# to the 25 cells; --json says the same; two runs give a block each; bad input is refused.
source "$(dirname "$0")/lib.sh"
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 1 --eval-seconds 1 \
  --seed 3 --threads 2 --out run --quiet
expect_status 0 "$FLYER" skeletons run --top 1000
contains out.txt "run: generation 1, 25 creatures, "
# The independent count: joint types root first, over the population (not the hall of fame).
$PY - run/checkpoint.json out.txt <<'PY' || fail "flyer skeletons disagrees with checkpoint.json: $(cat out.txt)"
import collections, json, sys
cells = json.load(open(sys.argv[1]))["population"]
want = collections.Counter(",".join(s["joint"] for s in c["genome"]["segments"]) for c in cells)
fit = {}
for c in cells:
    k = ",".join(s["joint"] for s in c["genome"]["segments"])
    if k not in fit or c["result"]["fitness"] > fit[k][1]:
        fit[k] = (c["id"], c["result"]["fitness"])
lines = open(sys.argv[2]).read().splitlines()
assert lines[0].endswith(f"25 creatures, {len(want)} skeletons"), lines[0]
rows = [l.split() for l in lines[2:]]
assert len(rows) == len(want), (len(rows), len(want))
counts = [int(r[0]) for r in rows]
assert counts == sorted(counts, reverse=True) and sum(counts) == 25, counts
for r in rows:
    count, segments, fid, joints = int(r[0]), int(r[1]), int(r[2]), r[4]
    assert want[joints] == count and segments == len(joints.split(",")), r
    assert fid == fit[joints][0], (r, fit[joints])
assert len(want) >= 2, "a single skeleton tests no order"
PY
# --top lists fewer, but counts all; --json says the same as the text.
expect_status 0 "$FLYER" skeletons run --top 1
[ "$(wc -l <out.txt)" -eq 3 ] || fail "--top 1 printed: $(cat out.txt)"
first=$(sed -n 3p out.txt)
head -1 out.txt >top1.txt
expect_status 0 "$FLYER" skeletons run --top 1 --json
$PY - out.txt "$first" top1.txt <<'PY' || fail "--json disagrees with the text: $(cat out.txt)"
import json, sys
j = json.load(open(sys.argv[1]))
r = sys.argv[2].split()
assert len(j) == 1 and j[0]["run"] == "run" and j[0]["creatures"] == 25, j
assert open(sys.argv[3]).read().strip().endswith(f"{j[0]['skeletons']} skeletons")
c = j[0]["commonest"]
assert len(c) == 1 and c[0]["creatures"] == int(r[0]) and c[0]["fittest_id"] == int(r[2]), c
assert ",".join(c[0]["joints"]) == r[4], c
PY
# Two runs: a block each, in the order given.
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 1 --eval-seconds 1 \
  --seed 4 --threads 2 --out run4 --quiet
expect_status 0 "$FLYER" skeletons run run4 --top 2
[ "$(grep -c 'generation 1, 25 creatures' out.txt)" -eq 2 ] || fail "$(cat out.txt)"
[ "$(grep -n '^run4:' out.txt | cut -d: -f1)" -gt 3 ] || fail "run4's block is not second: $(cat out.txt)"
# Bad input: one line, exit 2.
expect_one_line_error "$FLYER" skeletons
expect_one_line_error "$FLYER" skeletons no_such_run
mkdir empty
expect_one_line_error "$FLYER" skeletons empty
expect_one_line_error "$FLYER" skeletons run --top 0
echo "test_skeletons: ok"

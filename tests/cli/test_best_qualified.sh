# flyer best --qualified: the fittest distinct creatures of a run that meet the shipping rule,
# each skipped one named with its reason. On a 5x5 run of 2 s evaluations, over a rule of 1 s
# and 2 s flights, some of the fittest crash or fly slowly: they are skipped, and each picked
# genome passes flyer qualify with the same rule on its own.
source "$(dirname "$0")/lib.sh"
# Launched level: banked (evolve's default), none of this small run's 12 fittest flies 2 s. At
# eq. (14)'s heights its candidates hold the several skeletons --designs skeleton needs below.
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 2 --eval-seconds 2 \
  --seed 3 --threads 2 --launch-bank 0 --launch eq14 --out run --quiet
RULE=(--seconds 1 --cruise-seconds 2)
expect_status 0 "$FLYER" best run --top 3 --qualified --candidates 12 "${RULE[@]}" --threads 2 \
  --out picked
contains out.txt "distinct creatures that meet the shipping rule"
cp err.txt skipped.txt
grep -q "^flyer best: skipped id [0-9]* (fitness [-0-9.]*): 2 s flight" err.txt ||
  fail "no skipped candidate named: $(cat err.txt)"
picked=(picked/*.json)
[ "${#picked[@]}" -ge 1 ] || fail "nothing picked: $(cat out.txt)"
expect_status 0 "$FLYER" qualify "${picked[@]}" "${RULE[@]}" --threads 2
[ "$(grep -c ': qualifies$' out.txt)" -eq "${#picked[@]}" ] || fail "$(cat out.txt)"
# --banked-cruise DEG adds the rule's banked long flight, as flyer qualify flies it: each level
# pick that fails it launched banked 60 degrees (at least one does) is skipped for it, named,
# and each that passes it is still picked.
expect_status 0 "$FLYER" best run --top 3 --qualified --candidates 12 "${RULE[@]}" --threads 2 \
  --banked-cruise 60 --out picked60
cp err.txt skipped60.txt
failing=0
for g in picked/*.json; do
  id=$(json_get "$g" "j['meta']['id']")
  run "$FLYER" qualify "$g" "${RULE[@]}" --banked-cruise 60
  if [ "$status" = 3 ]; then
    failing=$((failing + 1))
    grep -q "skipped id $id (fitness [-0-9.]*): launched banked 60 deg, the 2 s flight ends" \
      skipped60.txt || fail "id $id fails the banked flight but was not skipped for it: $(cat skipped60.txt)"
  else
    [ "$status" = 0 ] || fail "qualify --banked-cruise 60 of $g: exit $status"
    grep -lq "\"id\": $id," picked60/*.json || fail "id $id passes the banked flight but was not picked"
  fi
done
[ "$failing" -ge 1 ] || fail "no level pick fails launched banked 60 degrees: nothing tested"
# The rule flies a run's creatures launched level, as flyer qualify flies a genome, whatever
# bank the run was bred at: the same run marked banked 60 degrees picks the same creatures.
cp -r run banked
$PY - banked <<'PY' || fail "could not mark the run banked"
import json, sys
for name in ("config.json", "checkpoint.json"):
    path = f"{sys.argv[1]}/{name}"
    j = json.load(open(path))
    (j["config"] if name == "checkpoint.json" else j["run"])["eval"]["launch_bank_deg"] = 60.0
    json.dump(j, open(path, "w"))
PY
expect_status 0 "$FLYER" best banked --top 3 --qualified --candidates 12 "${RULE[@]}" --threads 2 \
  --out picked_banked
[ "$(cd picked && cat ./*.json | md5sum)" = "$(cd picked_banked && cat ./*.json | md5sum)" ] ||
  fail "a banked run's qualified picks differ from the level run's"
# The plain pick of three holds a creature --qualified skipped.
expect_status 0 "$FLYER" best run --top 3 --json
skipped=0
for id in $(json_get out.txt '" ".join(str(i["id"]) for i in j)'); do
  grep -q "skipped id $id " skipped.txt && skipped=$((skipped + 1))
done
[ "$skipped" -ge 1 ] || fail "none of the plain best was skipped: $(cat skipped.txt)"
expect_one_line_error "$FLYER" best run --qualified --candidates 0
# --designs skeleton: another segment count or joint type makes another design. Where the size
# rule picks one skeleton among the same 12 candidates, this one picks more, each different.
skeletons='",".join(sorted(set(str(len(i["genome"]["segments"])) + ":" + "/".join(s["joint"] for s in i["genome"]["segments"]) for i in j)))'
expect_status 0 "$FLYER" best run --top 3 --qualified --candidates 12 "${RULE[@]}" --threads 2 \
  --json
by_size=$(json_get out.txt "$skeletons")
expect_status 0 "$FLYER" best run --top 3 --qualified --designs skeleton --candidates 12 \
  "${RULE[@]}" --threads 2 --json
by_skeleton=$(json_get out.txt "$skeletons")
cp out.txt skeleton_picks.txt
picks=$(json_get out.txt 'len(j)')
n_size=$(tr ',' '\n' <<<"$by_size" | wc -l)
n_skeleton=$(tr ',' '\n' <<<"$by_skeleton" | wc -l)
[ "$n_skeleton" -eq "$picks" ] || fail "two picks share a skeleton: $by_skeleton"
[ "$n_skeleton" -gt "$n_size" ] || fail "skeleton picks $by_skeleton, size picks $by_size"
expect_one_line_error "$FLYER" best run --designs shape
# A qualifier's twin (its skeleton, a 10% slower beat, 0.01 less fit) is skipped for its design,
# named with the one that ranks above it in its run; with two runs that one need not be picked
# at all (a fitter one of the design in the other run is), so the message does not say it is.
cp -r run twin_run
$PY - run/checkpoint.json picked/M1.json twin_run/checkpoint.json <<'PY' || fail "could not make the twin"
import copy, json, sys
j = json.load(open(sys.argv[1]))
top = json.load(open(sys.argv[2]))["meta"]["id"]
original = next(c for c in j["population"] + j["hall_of_fame"] if c["id"] == top)
twin = copy.deepcopy(original)
twin["id"], j["next_id"] = j["next_id"], j["next_id"] + 1
twin["genome"]["cycle_period"] *= 1.1
twin["result"]["fitness"] -= 0.01
weakest = min(range(len(j["population"])), key=lambda k: j["population"][k]["result"]["fitness"])
j["population"][weakest] = twin
json.dump(j, open(sys.argv[3], "w"))
print(top, twin["id"], file=open("twin_ids.txt", "w"))
PY
read -r top twin_id <twin_ids.txt
expect_status 0 "$FLYER" best twin_run --top 2 --qualified --designs skeleton --candidates 12 \
  "${RULE[@]}" --threads 2
grep -q "skipped id $twin_id (fitness [-0-9.]*): qualifies, but id $top, of its design, ranks above it in its run$" err.txt ||
  fail "the twin $twin_id is not skipped for the design of $top: $(cat err.txt)"
# --also: an earlier checkpoint of the run adds its creatures (this copy adds none new);
# another run's is refused.
cp run/checkpoint.json earlier.json
expect_status 0 "$FLYER" best run --top 3 --qualified --designs skeleton --candidates 12 \
  "${RULE[@]}" --threads 2 --json --also earlier.json
cmp -s out.txt skeleton_picks.txt || fail "the run's own checkpoint changed the picks"
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 1 --eval-seconds 1 \
  --seed 4 --threads 2 --out other --quiet
expect_one_line_error "$FLYER" best run --also other/checkpoint.json
contains err.txt "a checkpoint of another run (species medium, seed 4"
expect_one_line_error "$FLYER" best run --also missing.json
# Two runs of a species (seeds 3 and 4): each run's own picks, then the fittest of them, one
# of each skeleton first; each pick names its run, in the table and in its genome file.
expect_status 0 "$FLYER" best run --top 3 --designs skeleton --json
cp out.txt picks_run.txt
expect_status 0 "$FLYER" best other --top 3 --designs skeleton --json
cp out.txt picks_other.txt
expect_status 0 "$FLYER" best run other --top 3 --designs skeleton --json --out two
$PY - picks_run.txt picks_other.txt out.txt <<'PY' || fail "the picks of two runs: $(cat out.txt)"
import json, sys
own = {run: json.load(open(f)) for run, f in (("run", sys.argv[1]), ("other", sys.argv[2]))}
both = json.load(open(sys.argv[3]))
everyone = sorted((c for picks in own.values() for c in picks), key=lambda c: -c["result"]["fitness"])
assert len(both) == 3, len(both)
assert both[0]["id"] == everyone[0]["id"] and both[0]["run"] == everyone[0]["run"]
skeleton = lambda c: (len(c["genome"]["segments"]), tuple(s["joint"] for s in c["genome"]["segments"]))
assert len({skeleton(c) for c in both}) == 3, [skeleton(c) for c in both]
for c in both:
    assert any(o["id"] == c["id"] for o in own[c["run"]]), (c["run"], c["id"])
fitness = [c["result"]["fitness"] for c in both]
assert fitness == sorted(fitness, reverse=True), fitness
for k, c in enumerate(both, 1):
    assert json.load(open(f"two/M{k}.json"))["meta"]["run"] == c["run"], k
PY
expect_status 0 "$FLYER" best run other --top 3 --designs skeleton
grep -q "AR run$" out.txt || fail "no run column: $(cat out.txt)"
# --also with two runs: a checkpoint goes to the run of its seed. A copy of other's in which a
# creature of its hall of fame is the fittest of all gives the first pick, named as other's.
$PY - other/checkpoint.json other_earlier.json <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
c = j["hall_of_fame"][0]
c["id"], c["result"]["fitness"] = 999999, 99.0
json.dump(j, open(sys.argv[2], "w"))
PY
expect_status 0 "$FLYER" best run other --top 2 --designs skeleton --json --also other_earlier.json \
  --also earlier.json
[ "$(json_get out.txt '(j[0]["id"], j[0]["run"])')" = "(999999, 'other')" ] ||
  fail "the earlier checkpoint's creature is not other's first pick: $(cat out.txt)"
# One of neither run, or of a seed two runs share, is refused.
$PY -c 'import json, sys; j = json.load(open(sys.argv[1])); j["config"]["seed"] = 9; json.dump(j, open(sys.argv[2], "w"))' \
  earlier.json seed9.json
expect_one_line_error "$FLYER" best run other --also seed9.json
contains err.txt "seed9.json: a checkpoint of none of the runs given (species medium, seed 9)"
cp -r run twin
expect_one_line_error "$FLYER" best run twin --also earlier.json
contains err.txt "as both run and twin are: give one of them"
expect_status 0 "$FLYER" evolve --species heavy --grid 5x5 --generations 1 --eval-seconds 0.5 \
  --seed 4 --threads 2 --out heavy --quiet
expect_one_line_error "$FLYER" best run heavy
contains err.txt "heavy: a run of species heavy, run of medium"
echo "best --qualified: ok"

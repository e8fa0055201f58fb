# flyer converge: the convergence test of SPEC section 7 from the command line, and
# --substeps on the commands that fly.
source "$(dirname "$0")/lib.sh"

# The shipped H1 of the first runs flies 45 s only at the bare species step: at one sub-step
# (and the first runs' Euler servo and explicit step) it is a coarse-step artefact, not
# converged (exit 3).
expect_status 3 "$FLYER" converge "$GENOMES/coarse_step_H1.json" --substeps 1 --servo euler \
  --integrator explicit --seconds 45
grep -q "NOT converged at 1 sub-steps" out.txt || fail "no verdict: $(cat out.txt)"
grep -q "ends completed vs crashed" out.txt || fail "no reason: $(cat out.txt)"
# With the default sub-steps the same genome converges (it crashes, the same way each time).
expect_status 0 "$FLYER" converge "$GENOMES/coarse_step_H1.json" --seconds 45 --json
$PY - <<'PY' || fail "converge --json: $(cat out.txt)"
import json
[c] = json.load(open("out.txt"))
assert c["converged"] and c["differences"] == [], c
n = c["substeps"]
assert [f["substeps"] for f in c["flights"]] == [n, 2 * n, 4 * n], c["flights"]
assert n > 1, n
assert all(f["end_reason"] == "crashed" for f in c["flights"]), c["flights"]
# Each flight carries its evaluation: the fitness and eq. (13)'s terms.
for f in c["flights"]:
    e = f["evaluation"]
    assert e["fitness"] == f["fitness"] and e["flight_time_s"] == f["flight_time_s"], f
    assert all(0 < e[t] <= 1 for t in ("speed_term", "equilibrium_term", "moment_term",
                                        "torque_term")), e
PY
cp out.txt three.json
# --flights 2: the same n and 2n flights, without the 4n one.
expect_status 0 "$FLYER" converge "$GENOMES/coarse_step_H1.json" --seconds 45 --json --flights 2
$PY - <<'PY' || fail "converge --flights 2: $(cat out.txt)"
import json
[two], [three] = json.load(open("out.txt")), json.load(open("three.json"))
assert two["flights"] == three["flights"][:2], (two["flights"], three["flights"])
assert two["converged"] and two["fine_differences"] == [], two
PY
expect_one_line_error "$FLYER" converge "$GENOMES/coarse_step_H1.json" --flights 4

# simulate --json says how many sub-steps the flight took; a recording keeps one frame per
# species step whatever that count.
expect_status 0 "$FLYER" simulate "$CREATURES/medium/M1.json" --seconds 1 --substeps 3 \
  --out m1.rec --json
$PY -c "import json; j = json.load(open('out.txt')); assert j['substeps'] == 3, j" ||
  fail "simulate --json substeps: $(cat out.txt)"
expect_status 0 "$FLYER" export m1.rec --csv m1.csv
[ "$(($(wc -l <m1.csv) - 1))" -eq 101 ] || fail "expected 101 frames, got $(wc -l <m1.csv) lines"

# Bad --substeps: one line naming the option and its range, exit 2, no output file.
for bad in 0 -1 abc 1001 2.5 ""; do
  expect_one_line_error "$FLYER" simulate "$CREATURES/medium/M1.json" --substeps "$bad" --out x.rec
  grep -q -- "--substeps" err.txt || fail "message does not name --substeps: $(cat err.txt)"
  grep -q "1 to 1000" err.txt || fail "message does not give the range: $(cat err.txt)"
  [ ! -e x.rec ] || fail "a recording was written for --substeps $bad"
  expect_one_line_error "$FLYER" converge "$CREATURES/medium/M1.json" --substeps "$bad"
  expect_one_line_error "$FLYER" disturb "$CREATURES/medium/M1.json" --pitch up --substeps "$bad" \
    --out d
  expect_one_line_error "$FLYER" table nowhere --substeps "$bad"
  expect_one_line_error "$FLYER" figures --runs nowhere --out f --substeps "$bad"
  expect_one_line_error "$FLYER" batch-render --runs nowhere --out b --substeps "$bad"
  expect_one_line_error "$FLYER" strouhal "$CREATURES/medium/M1.json" --substeps "$bad"
  expect_one_line_error "$FLYER" evolve --species medium --population 25 --generations 1 \
    --substeps "$bad" --out run_$RANDOM
done
[ -z "$(ls -d run_* 2>/dev/null)" ] || fail "evolve left a run directory for bad --substeps"
expect_one_line_error "$FLYER" converge "$CREATURES/medium/M1.json" --servo midpoint

# --integrator: corrected (the default), midpoint or explicit (issue 10's), named in what is
# written.
expect_one_line_error "$FLYER" converge "$CREATURES/medium/M1.json" --integrator rk4
grep -q -- "--integrator" err.txt || fail "the message does not name --integrator: $(cat err.txt)"
expect_one_line_error "$FLYER" simulate "$CREATURES/medium/M1.json" --integrator exact
expect_one_line_error "$FLYER" evolve --species medium --population 25 --generations 1 \
  --integrator euler --out run_bad_integrator
[ ! -e run_bad_integrator ] || fail "evolve left a run directory for a bad --integrator"
for i in corrected midpoint explicit; do
  expect_status 0 "$FLYER" simulate "$CREATURES/medium/M1.json" --seconds 3 --integrator $i \
    --json --out m1_$i.rec
  [ "$(json_get out.txt 'j["integrator"]')" = "$i" ] || fail "--json does not name $i: $(cat out.txt)"
  expect_status 0 "$FLYER" simulate "$CREATURES/medium/M1.json" --seconds 3 --integrator $i
  contains out.txt "$i sub-steps each"
done
cmp -s m1_corrected.rec m1_explicit.rec && fail "corrected and explicit flew the same bytes"
cmp -s m1_corrected.rec m1_midpoint.rec && fail "corrected and midpoint flew the same bytes"
# A recording says which it was flown with; flying again from it is refused like any flight option.
expect_one_line_error "$FLYER" render m1_corrected.rec --still s.png --integrator explicit
expect_status 0 "$FLYER" converge "$CREATURES/medium/M1.json" --seconds 5 --integrator explicit \
  --json
[ "$(json_get out.txt 'j[0]["integrator"]')" = explicit ] || fail "converge --json: $(cat out.txt)"

# disturb flies its two flights at the sub-steps asked for.
for n in 1 2; do
  expect_status 0 "$FLYER" disturb "$CREATURES/medium/M1.json" --pitch up --settle 0.5 \
    --after-steps 50 --no-render --substeps $n --out dist$n
done
cmp -s dist1/pitch_up_10Nm/profile.csv dist2/pitch_up_10Nm/profile.csv &&
  fail "disturb --substeps 2 gave the profile of --substeps 1"
# --launch as evolve takes it: the medium glider (0.95 g/cm2) starts at 14.6 m by eq. (14) and
# at the species' 10 m fixed.
for launch in eq14 fixed; do
  run "$FLYER" converge "$CREATURES/medium/glider.json" --seconds 2 --launch $launch --json
  [ "$status" = 0 ] || [ "$status" = 3 ] || fail "converge --launch $launch: exit $status"
  cp out.txt "launch_$launch.json"
done
check "abs(__import__('json').load(open('launch_eq14.json'))[0]['flights'][0]['altitude_start_m'] - 14.6) < 0.1" "eq14 launch height"
check "abs(__import__('json').load(open('launch_fixed.json'))[0]['flights'][0]['altitude_start_m'] - 10.0) < 0.1" "fixed launch height"
expect_one_line_error "$FLYER" converge "$CREATURES/medium/glider.json" --launch high
# --launch-bank as evolve takes it: the level-bred M1, which cruises 45 s from a level launch,
# crashes at 16.6 s launched banked 60 degrees. (1 degree is enough, at 61 s: Evaluation.
# ABankedLaunchShowsTheSpiralThatALevelOneHides; this is the option's way through converge,
# 8 -> 2 s here.)
run "$FLYER" converge "$GENOMES/level_bred_M1.json" --seconds 20 --launch-bank 60 --flights 2 --json
[ "$(json_get out.txt "j[0]['flights'][0]['end_reason']")" = crashed ] ||
  fail "M1 launched banked 60 degrees did not crash in 20 s: $(cat out.txt)"
expect_one_line_error "$FLYER" converge "$CREATURES/medium/M1.json" --launch-bank -91
echo "converge: ok"

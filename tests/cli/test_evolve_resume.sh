source "$(dirname "$0")/lib.sh"
# A run's files, a run kept as config and checkpoint alone, a run from before the integrator
# existed, and a finished run extended.
args=(--species medium --population 25 --generations 5 --eval-seconds 2 --seed 7)

expect_status 0 "$FLYER" evolve "${args[@]}" --threads 2 --out ref
for f in config.json stats.csv hall_of_fame.json checkpoint.json best/gen_0000.json best/gen_0005.json; do
  [ -s "ref/$f" ] || fail "ref/$f missing"
done
[ "$(wc -l <ref/stats.csv)" -eq 7 ] || fail "stats.csv should have a header and 6 rows"
head -1 ref/stats.csv | grep -q '^generation,evaluations,best_fitness,mean_fitness,best_flight_time_s,mean_flight_time_s,mean_speed_ratio,mean_equilibrium,mean_moment,mean_torque,morph_errors,clapping,early_terminated,wall_s' \
  || fail "stats.csv header: $(head -1 ref/stats.csv)"

digest ref

# A run killed with SIGKILL resumes to the same bits: tests/soak/kill_resume.sh
# (soak.kill_resume) kills a run five times, from its initial population on, and resumes it
# on another number of threads each time.

# A run kept as its config.json and checkpoint.json alone (as docs/results/ keeps the long
# runs) resumes: best/ and the rest are made again from the checkpoint.
mkdir kept
cp ref/config.json ref/checkpoint.json kept/
expect_status 0 "$FLYER" evolve --resume kept --threads 1
digest kept
cmp -s ref.stats kept.stats || fail "a run kept as config and checkpoint resumed to other stats"
cmp -s ref.state kept.state || fail "a run kept as config and checkpoint resumed to another population"
[ -s kept/best/gen_0005.json ] && [ -s kept/hall_of_fame.json ] || fail "kept/: best/ or hall of fame not made again"

# The config names the run's integrator. A run made before the integrator existed was flown
# explicit, and its config (like an explicit run's) has no "integrator" in run.eval: such a run
# resumes explicit, to the bits of an uninterrupted explicit run, not a corrected one.
[ "$(json_get ref/config.json 'j["run"]["eval"]["integrator"]')" = corrected ] ||
  fail "config.json does not name the corrected integrator"
[ "$(json_get ref/checkpoint.json 'j["config"]["eval"]["integrator"]')" = corrected ] ||
  fail "checkpoint.json does not name the corrected integrator"
short=(--species medium --population 25 --eval-seconds 2 --seed 7 --threads 2)
expect_status 0 "$FLYER" evolve "${short[@]}" --generations 3 --integrator explicit --out explicit
expect_status 0 "$FLYER" evolve "${short[@]}" --generations 3 --out corrected
expect_status 0 "$FLYER" evolve "${short[@]}" --generations 1 --integrator explicit --out old
$PY - <<'PY' || fail "could not make old/ a run from before the integrator"
import json
for name in ["old/config.json", "old/checkpoint.json"]:
    j = json.load(open(name))
    ev = (j["run"] if "run" in j else j["config"])["eval"]
    assert "integrator" not in ev, name + " names the explicit integrator"
    j.pop("integrator", None)  # the summary line old configs lack too
    json.dump(j, open(name, "w"), indent=2)
PY
expect_status 0 "$FLYER" evolve --resume old --generations 3 --threads 2
for d in explicit corrected old; do digest $d; done
cmp -s explicit.state old.state || fail "a run without an integrator did not resume explicit"
cmp -s explicit.stats old.stats || fail "a run without an integrator resumed to other stats"
cmp -s explicit.state corrected.state && fail "explicit and corrected runs bred the same population"

# Extending a finished run continues it.
expect_status 0 "$FLYER" evolve --resume kept --generations 6 --threads 2
[ "$(wc -l <kept/stats.csv)" -eq 8 ] || fail "resume --generations 6 did not add a row"
[ -s kept/best/gen_0006.json ] || fail "resume --generations 6 wrote no best/gen_0006.json"
echo ok

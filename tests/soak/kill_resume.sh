# kill_resume.sh FLYER ROOT [KILLS]: an evolution killed with SIGKILL at KILLS random moments
# (default 20) and resumed each time, on one thread or two, ends with the uninterrupted run's
# stats.csv (without wall_s), hall of fame and population. Prints the kills that landed and where.
source "$(cd "$(dirname "$0")/../cli" && pwd)/lib.sh"
kills="${3:-20}"
args=(--species medium --grid 5x5 --generations 6 --eval-seconds 2 --seed 11 --threads 2 --quiet)
start=$(date +%s.%N)
expect_status 0 "$FLYER" evolve "${args[@]}" --out ref
took=$($PY -c "print($(date +%s.%N) - $start)")
digest ref

landed=0
for ((k = 1; k <= kills; k++)); do
  if [ -f run/config.json ]; then
    # Resumed on one thread and on two in turn: the same bits either way.
    "$FLYER" evolve --resume run --threads $((1 + k % 2)) --quiet >/dev/null 2>err.txt &
  else
    rm -rf run  # killed before its config: nothing to resume, as a user would start again
    "$FLYER" evolve "${args[@]}" --out run >/dev/null 2>err.txt &
  fi
  pid=$!
  # The kills walk through the run: kill k comes once generation (k - 1) * G / KILLS is saved
  # (the first during the initial population), after a random part of a generation's time,
  # so they land in evaluations, between generations and in checkpoint writes alike.
  target=$(( k == 1 ? -2 : (k - 1) * 6 / kills - 1 ))
  while kill -0 "$pid" 2>/dev/null; do
    rows=0
    [ -f run/stats.csv ] && rows=$(wc -l <run/stats.csv)
    [ "$rows" -ge $((target + 2)) ] && break
    sleep 0.02
  done
  sleep "$($PY -c "import random; random.seed($k); print(round(random.uniform(0, $took / 7), 3))")"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  status=$?
  if [ "$status" -eq 137 ]; then
    landed=$((landed + 1))
  elif [ "$status" -ne 0 ]; then
    cat err.txt
    fail "kill $k: the run exited $status before it was killed"
  fi
  gen="-"
  [ -f run/checkpoint.json ] && gen=$(json_get run/checkpoint.json 'j["generation"]')
  echo "kill $k: exit $status, checkpoint at generation $gen"
  [ "$status" -eq 0 ] && break  # finished before the kill: nothing left to interrupt
done
if [ -f run/config.json ]; then
  expect_status 0 "$FLYER" evolve --resume run --threads 2 --quiet
else
  expect_status 0 "$FLYER" evolve "${args[@]}" --out run
fi
# A pass that killed nothing tested nothing.
[ "$landed" -ge 1 ] || fail "no kill landed: the run finished before the first kill"
digest run
cmp -s ref.stats run.stats || { diff ref.stats run.stats | head; fail "stats differ after $landed kills"; }
cmp -s ref.state run.state || fail "population or hall of fame differ after $landed kills"
echo "kill_resume: $landed kills landed, results equal to the uninterrupted run"

# tools/article_runs.sh pick SPECIES: flyer best over the species' two seeds once both are
# finished, never the fixed-launch comparison run, the picks and what best printed kept in
# docs/results/article/picks/SPECIES/. Here in a copy of the script's tree with runs of one
# generation (ARTICLE_GENERATIONS=1) and a rule of 1 s and 2 s flights.
source "$(dirname "$0")/lib.sh"
mkdir -p tree/tools tree/runs
cp "$ROOT/tools/article_runs.sh" tree/tools/
export FLYER ARTICLE_GENERATIONS=1
RULE=(--seconds 1 --cruise-seconds 2)
evolve() {  # evolve RUN SEED: a 5x5 medium run, launched level at eq. (14)'s heights
  expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 1 \
    --eval-seconds 2 --seed "$2" --threads 2 --launch-bank 0 --launch eq14 --out "tree/runs/$1" \
    --quiet
}
expect_status 0 bash tree/tools/article_runs.sh status
contains out.txt "article2-small-s2: generation -1 of 1"
# Seed 2 not started: refused, nothing kept.
evolve article2-medium-s1-eq14 3
expect_status 1 bash tree/tools/article_runs.sh pick medium "${RULE[@]}"
contains err.txt "article2-medium-s2 stands at generation -1 of 1"
[ -e tree/docs/results/article/picks/medium ] && fail "an unfinished pick left a folder"
evolve article2-medium-s2 4
# The fixed-launch run is another seed-1 run: its creatures must not be picked.
evolve article2-medium-s1 5
expect_status 0 bash tree/tools/article_runs.sh pick medium "${RULE[@]}"
cp out.txt said.txt
kept=tree/docs/results/article/picks/medium
cmp -s said.txt "$kept/picks.txt" || fail "what pick printed is not $kept/picks.txt"
contains "$kept/picks.txt" "distinct creatures that meet the shipping rule"
grep -q "picks/medium.tmp" "$kept/picks.txt" && fail "picks.txt names the temporary folder"
picked=("$kept"/M*.json)
[ -s "${picked[0]}" ] || fail "no genome kept: $(cat "$kept/picks.txt")"
for g in "${picked[@]}"; do
  run=$(json_get "$g" "j['meta']['run']")
  case "$run" in
  runs/article2-medium-s1-eq14 | runs/article2-medium-s2) ;;
  *) fail "$g comes from $run" ;;
  esac
done
# The same picks as flyer best over the two runs with the script's options.
(cd tree && "$FLYER" best runs/article2-medium-s1-eq14 runs/article2-medium-s2 --top 4 \
  --qualified --designs skeleton --banked-cruise 2 --candidates 40 --threads 2 --out direct \
  --prefix M "${RULE[@]}" >../direct.txt 2>&1) || fail "flyer best: $(cat direct.txt)"
diff <(grep -v '^wrote ' direct.txt) <(grep -v '^wrote ' "$kept/picks.txt") >/dev/null ||
  fail "pick differs from flyer best: $(diff direct.txt "$kept/picks.txt")"
for g in tree/direct/*.json; do
  cmp -s "$g" "$kept/$(basename "$g")" || fail "$kept/$(basename "$g") differs from flyer best's"
done
# An option flyer best refuses: its message, its exit status, the kept picks untouched.
expect_status 2 bash tree/tools/article_runs.sh pick medium --top 0
grep -q "^flyer best: .*--top" err.txt || fail "flyer best's refusal not shown: $(cat err.txt)"
cmp -s said.txt "$kept/picks.txt" || fail "a refused pick changed $kept"
[ -e "$kept.tmp" ] && fail "a refused pick left $kept.tmp"
expect_status 2 bash tree/tools/article_runs.sh pick tiny
expect_status 2 bash tree/tools/article_runs.sh frobnicate
echo "article_runs: ok"

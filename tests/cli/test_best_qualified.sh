# flyer best --qualified: the fittest distinct creatures of a run that meet the shipping rule,
# each skipped one named with its reason. On a 5x5 run of 2 s evaluations, over a rule of 1 s
# and 2 s flights, some of the fittest crash or fly slowly: they are skipped, and each picked
# genome passes flyer qualify with the same rule on its own.
source "$(dirname "$0")/lib.sh"
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 2 --eval-seconds 2 \
  --seed 3 --threads 2 --out run --quiet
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
# The plain pick of three holds a creature --qualified skipped.
expect_status 0 "$FLYER" best run --top 3 --json
skipped=0
for id in $(json_get out.txt '" ".join(str(i["id"]) for i in j)'); do
  grep -q "skipped id $id " skipped.txt && skipped=$((skipped + 1))
done
[ "$skipped" -ge 1 ] || fail "none of the plain best was skipped: $(cat skipped.txt)"
expect_one_line_error "$FLYER" best run --qualified --candidates 0
echo "best --qualified: ok"

# The shipped creatures of the article runs meet the shipping rule as the article-runs issue
# writes it: each passes flyer converge over its 45 s evaluation, flies 120 s at the converged
# sub-steps without crashing at 0.8 V_mp or more, has its wing loading and aspect ratio in
# range, and, bred with a banked launch, also flies 120 s launched banked 2 degrees
# (--banked-cruise 2; test_qualify checks that the rule fails a creature that spirals in).
# --converge-evaluation-only leaves out our stricter test of the 120 s flight's own
# convergence (at twice the sub-steps too): 42% less flying, which keeps S1-S4 inside CI's 20
# minutes. They passed that one too when shipped (docs/RESULTS.md, "The shipping rule in
# CI"). S1-S4 come from runs/article2-small-s1 and runs/article2-small-s2, M1-M4 from
# runs/article2-medium-s1-eq14 and runs/article2-medium-s2, H1-H4 from runs/article2-heavy-s2
# (generation 150 each; picked over both seeds of the species). The small ones go first: at
# 10-25 sub-steps of a 5 ms step and 10-20 Hz beats they are most of the cost.
# Their 45 s flights at the sub-steps are also docs/RESULTS.md's Table 2: the table there must
# be what the program prints today (tools/results_tables.py --check, which reads the flights
# from qualify's JSON rather than flying them again).
# Under CTest the flights are kept in $FLYER_QUALIFY_JSON for
# shipped.same_flights_as_the_reference, which compares them with the reference flights.
source "$(dirname "$0")/lib.sh"
[ -n "${FLYER_QUALIFY_JSON:-}" ] && rm -f "$FLYER_QUALIFY_JSON"
expect_status 0 "$FLYER" qualify "$CREATURES"/small/S{1,2,3,4}.json "$CREATURES"/medium/M{1,2,3,4}.json \
  "$CREATURES"/heavy/H{1,2,3,4}.json --banked-cruise 2 --converge-evaluation-only --threads 2 --json
cp out.txt qualify.json
if [ -n "${FLYER_QUALIFY_JSON:-}" ]; then
  cp qualify.json "$FLYER_QUALIFY_JSON.tmp" && mv "$FLYER_QUALIFY_JSON.tmp" "$FLYER_QUALIFY_JSON"
fi
check "[q['name'] for q in __import__('json').load(open('qualify.json')) if not q['qualifies']] == []" \
  "expected 12 that qualify: $(head -c 2000 qualify.json)"
check "[q['banked']['end_reason'] for q in __import__('json').load(open('qualify.json'))] == ['completed'] * 12" \
  "S1-S4, M1-M4 and H1-H4 launched banked 2 degrees: $(head -c 2000 qualify.json)"
echo "shipped creatures qualify: ok"
$PY "$ROOT/tools/results_tables.py" --flyer "$FLYER" --assets "$ROOT/assets" \
  --qualify-json qualify.json --check "$ROOT/docs/RESULTS.md" >table.txt ||
  fail "docs/RESULTS.md's Table 2 is not what flyer prints: $(cat table.txt)"
echo "Table 2 of docs/RESULTS.md: ok"

# The shipped creatures of the article runs meet the shipping rule as the article-runs issue
# writes it: each passes flyer converge over its 45 s evaluation, flies 120 s at the converged
# sub-steps without crashing at 0.8 V_mp or more, and has its wing loading and aspect ratio in
# range. --converge-evaluation-only leaves out our stricter test of the 120 s flight's own
# convergence (at twice the sub-steps too): 42% less flying, which keeps S1-S4 inside CI's 20
# minutes. They passed that one too when shipped (docs/RESULTS.md, "The shipping rule in
# CI"). S1-S4 come from runs/article-small-s1 (picked at generations 141-150), M1-M4
# from runs/article-medium-s1, H1-H4 from runs/article-heavy-s1. The small ones go first: at
# 17-24 sub-steps they are most of the cost.
source "$(dirname "$0")/lib.sh"
expect_status 0 "$FLYER" qualify "$CREATURES"/small/S{1,2,3,4}.json "$CREATURES"/medium/M{1,2,3,4}.json \
  "$CREATURES"/heavy/H{1,2,3,4}.json --converge-evaluation-only --threads 2
[ "$(grep -c ': qualifies$' out.txt)" -eq 12 ] || fail "expected 12 that qualify: $(cat out.txt)"
echo "shipped creatures qualify: ok"

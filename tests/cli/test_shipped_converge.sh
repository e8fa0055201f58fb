# Every shipped hand-designed creature passes the convergence test of SPEC section 7 at the
# default sub-steps over 45 s (flyer converge exits 3 if one does not).
source "$(dirname "$0")/lib.sh"
expect_status 0 "$FLYER" converge "$CREATURES"/{small,medium,heavy}/{glider,flapper}.json --seconds 45
[ "$(grep -c ': converged at' out.txt)" -eq 6 ] || fail "expected 6 verdicts: $(cat out.txt)"
echo "shipped creatures converge: ok"

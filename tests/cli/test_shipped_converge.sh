# Every shipped hand-designed creature passes the convergence test of SPEC section 7 at the
# default sub-steps over 45 s (flyer converge exits 3 if one does not). The verdict needs the
# flights at n and 2n sub-steps; the 4n flight (--flights 3) tells more but not whether it
# passes, and took 13 of the test's 23 s of CPU.
source "$(dirname "$0")/lib.sh"
expect_status 0 "$FLYER" converge "$CREATURES"/{small,medium,heavy}/{glider,flapper}.json --seconds 45 \
  --flights 2
[ "$(grep -c ': converged at' out.txt)" -eq 6 ] || fail "expected 6 verdicts: $(cat out.txt)"
echo "shipped creatures converge: ok"

# flyer qualify: the shipping rule (45 s converged; 120 s converged, completed, >= 0.8 V_mp;
# wings in range) on real flights. The first runs' M1 (kept in tests/data) glides down from
# 10 m and crashes at 50.0 s, so it fails the 120 s flight, and only that; over a shorter rule
# it qualifies.
source "$(dirname "$0")/lib.sh"
M1="$GENOMES/first_runs_M1.json"
expect_status 3 "$FLYER" qualify "$M1" --threads 2
contains out.txt "M1 (medium): does NOT qualify (120 s flight ends crashed at 50.0 s)"
expect_status 0 "$FLYER" qualify "$M1" --seconds 5 --cruise-seconds 10 --threads 2 --json
[ "$(json_get out.txt 'j[0]["qualifies"]')" = True ] || fail "M1 over 10 s: $(cat out.txt)"
[ "$(json_get out.txt 'len(j[0]["cruise"]["flights"])')" = 2 ] || fail "expected 2 flights (n, 2n)"
ratio=$(json_get out.txt 'j[0]["speed_ratio"]')
$PY -c "import sys; r=float(sys.argv[1]); sys.exit(0 if 0.8 <= r <= 1.2 else 1)" "$ratio" ||
  fail "speed ratio $ratio"
# --converge-evaluation-only flies the long flight at n alone: the same verdict, one cruise
# flight, its convergence shown as not tested.
expect_status 0 "$FLYER" qualify "$M1" --seconds 5 --cruise-seconds 10 --converge-evaluation-only --json
[ "$(json_get out.txt 'len(j[0]["cruise"]["flights"])')" = 1 ] || fail "expected 1 cruise flight"
[ "$(json_get out.txt 'len(j[0]["evaluation"]["flights"])')" = 2 ] || fail "expected 2 evaluation flights"
[ "$(json_get out.txt 'j[0]["cruise_convergence_tested"]')" = False ] || fail "$(cat out.txt)"
[ "$(json_get out.txt 'j[0]["speed_ratio"]')" = "$ratio" ] || fail "another cruise: $(cat out.txt)"
expect_status 0 "$FLYER" qualify "$M1" --seconds 5 --cruise-seconds 10 --converge-evaluation-only
contains out.txt "M1 (medium): qualifies"
contains out.txt "   10 s: not tested    at"
# Asking for more speed than it flies fails that condition alone.
expect_status 3 "$FLYER" qualify "$M1" --seconds 5 --cruise-seconds 10 --min-speed-ratio 1.5
contains out.txt "10 s flight at"
contains out.txt "V_mp (< 1.5))"
# A creature whose body tumbles (tests/data: the heavy run's id 19992, which climbs converged
# at 0.95 V_mp with the explicit step it was bred with) fails by its tilt alone; M1 stays near
# upright; --max-tilt sets the bound. At the corrected default's 15 sub-steps the tumble does
# not converge either (docs/RESULTS.md, "The automatic rule, calibrated"); at 30 it does.
expect_status 3 "$FLYER" qualify "$GENOMES/tumbling_heavy.json" --seconds 5 --cruise-seconds 10 \
  --integrator explicit
contains out.txt "tumbling_heavy (heavy): does NOT qualify (10 s flight tumbles (tilted 180 deg from upright, > 90))"
expect_status 3 "$FLYER" qualify "$GENOMES/tumbling_heavy.json" --seconds 5 --cruise-seconds 10 \
  --substeps 30
contains out.txt "tumbling_heavy (heavy): does NOT qualify (10 s flight tumbles (tilted 180 deg from upright, > 90))"
expect_status 3 "$FLYER" qualify "$GENOMES/tumbling_heavy.json" --seconds 5 --cruise-seconds 10
contains out.txt "5 s flight not converged"
expect_status 0 "$FLYER" qualify "$M1" --seconds 5 --cruise-seconds 10 --json
$PY -c "import json; t = json.load(open('out.txt'))[0]['max_tilt_deg']; assert 0 < t < 20, t" ||
  fail "M1's tilt: $(cat out.txt)"
expect_status 3 "$FLYER" qualify "$M1" --seconds 5 --cruise-seconds 10 --max-tilt 1
contains out.txt "10 s flight tumbles (tilted"
# Input errors are one line naming the option or file.
expect_one_line_error "$FLYER" qualify "$M1" --cruise-seconds 0
expect_one_line_error "$FLYER" qualify "$M1" --launch high
expect_one_line_error "$FLYER" qualify missing.json
echo "qualify: ok"
# Launched banked 2 degrees, the M1 shipped from the level-launched runs (kept as
# tests/data/genomes/level_bred_M1.json) spirals into the ground at 58.6 s,
# and the rule with --banked-cruise says so (exit 3); H1 flies on and still qualifies. (A 70 s
# long flight shows it at 58% of the 120 s rule's flying.)
expect_status 3 "$FLYER" qualify "$GENOMES/level_bred_M1.json" "$CREATURES/heavy/H1.json" \
  --banked-cruise 2 --converge-evaluation-only --threads 2 --cruise-seconds 70 --json
check "[q['qualifies'] for q in __import__('json').load(open('out.txt'))] == [False, True]" \
  "--banked-cruise 2: M1 should fail and H1 qualify: $(cat out.txt | head -c 300)"
contains out.txt "launched banked 2 deg, the 70 s flight ends crashed at 58.6 s"
check "__import__('json').load(open('out.txt'))[1]['banked']['end_reason'] == 'completed'" "H1's banked flight"
expect_one_line_error "$FLYER" qualify "$CREATURES/medium/M1.json" --banked-cruise 95

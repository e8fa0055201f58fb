source "$(dirname "$0")/lib.sh"

# A bird of the table: the Herring gull (0.925 kg, span 1.35 m), S_b = 0.00813 m^0.666.
sb=$($PY -c "print(0.00813 * 0.925 ** 0.666)")
expect_status 0 "$FLYER" power-curve --mass 0.925 --half-span 0.675 --frontal-area "$sb" --json
check "abs($(json_get out.txt "j['v_mp_m_s']") / 11.8479 - 1) < 0.01" "gull V_mp"
check "abs($(json_get out.txt "j['v_mc_m_s'] / j['v_mp_m_s']") - 3 ** 0.25) < 1e-9" "V_mc/V_mp"

# From a genome, agreeing with flyer info; the curve as CSV with its minimum at V_mp.
expect_status 0 "$FLYER" info "$GENOMES/valid.json" --json
vmp=$(json_get out.txt "j['v_mp_m_s']")
expect_status 0 "$FLYER" power-curve "$GENOMES/valid.json" --json --csv curve.csv --points 3000
check "abs($(json_get out.txt "j['v_mp_m_s']") - $vmp) < 1e-12" "genome V_mp differs from info"
$PY - curve.csv "$vmp" <<'PYEOF' || fail "curve minimum is not at V_mp"
import csv, sys
rows = [(float(r["speed_m_s"]), float(r["total_w"])) for r in csv.DictReader(open(sys.argv[1]))]
v_min = min(rows, key=lambda r: r[1])[0]
assert abs(v_min / float(sys.argv[2]) - 1) < 0.01, v_min
PYEOF

expect_status 0 "$FLYER" power-curve --mass 2 --half-span 1 --frontal-area 0.01
contains out.txt "V_mp"
expect_one_line_error "$FLYER" power-curve --mass 2 --half-span 1
expect_one_line_error "$FLYER" power-curve --mass -2 --half-span 1 --frontal-area 0.01
expect_one_line_error "$FLYER" power-curve "$GENOMES/valid.json" --mass 2
expect_one_line_error "$FLYER" power-curve --mass 2 --half-span 1 --frontal-area 0.01 --csv /nonexistent/dir/c.csv
echo ok

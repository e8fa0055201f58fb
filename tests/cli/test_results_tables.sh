# tools/results_tables.py --summary and --lateral: the summary and lateral-stability tables of
# docs/RESULTS.md from flyer info, simulate, strouhal and disturb, and --check against a
# Markdown file. On the medium flapper as M1 (45 s flights for under a second) and gliders as
# M2-M4 (they reach the ground in 4 s), and, for each roll path and flight end, on metrics and
# flights made up here.
source "$(dirname "$0")/lib.sh"
real_python=python3
[ -x /usr/bin/python3 ] && real_python=/usr/bin/python3
$real_python - "$ROOT/tools" <<'PY' || fail "the summary's cells"
import sys
sys.path.insert(0, sys.argv[1])
from results_tables import ends, roll_cell
m = {"peak_deviation_deg": -40.6, "return_within_10pct_s": 4.98, "altitude_lost_m": 0.8655,
     "flown_after_impulse_s": 40.0}
assert roll_cell(dict(m, path="levels_out")) == "levels out at 4.98 s, 0.87 m lost"
assert roll_cell(dict(m, path="levels_out", altitude_lost_m=-0.005)) == "levels out at 4.98 s, no height lost"
assert roll_cell(dict(m, path="falling_spiral", altitude_lost_m=3.49)) == "falling spiral, 3.5 m lost"
assert roll_cell(dict(m, path="flat_spiral")) == "flat spiral, 0.87 m lost"
assert roll_cell(dict(m, path="crash", flown_after_impulse_s=1.445, peak_deviation_deg=-179.7)) == \
    "rolls over, crashes 1.445 s after"
assert roll_cell(dict(m, path="crash", flown_after_impulse_s=0.44)) == "crashes 0.44 s after"
assert ends({"end_reason": "completed", "flight_time_s": 120.0}, "flies the 120 s") == "flies the 120 s"
assert ends({"end_reason": "crashed", "flight_time_s": 70.61}, "completed") == "crashes at 70.6 s"
assert ends({"end_reason": "nonviable", "flight_time_s": 0.3}, "completed") == "ends nonviable at 0.3 s"
from results_tables import degrees
assert [degrees(x) for x in (0.27, 10.4, 43.2, 0.005, 2e-5, 4.2e-10, 0.0)] == \
    ["0.27°", "10°", "43°", "5·10⁻³°", "2·10⁻⁵°", "4·10⁻¹⁰°", "0°"], [degrees(x) for x in (0.27, 0.005)]
PY
mkdir -p assets/creatures/medium
cp "$CREATURES/medium/flapper.json" assets/creatures/medium/M1.json
for k in 2 3 4; do cp "$CREATURES/medium/glider.json" "assets/creatures/medium/M$k.json"; done
expect_status 0 $real_python "$ROOT/tools/results_tables.py" --flyer "$FLYER" --assets assets \
  --species medium --summary
cp out.txt table.md
[ "$(grep -c '^| M[1-4] |' table.md)" = 4 ] || fail "not four rows: $(cat table.md)"
# Each cell from the program, asked here on its own.
expect_status 0 "$FLYER" info assets/creatures/medium/M1.json --json
mass=$(json_get out.txt "'%.3f' % j['mass_kg']")
expect_status 0 "$FLYER" simulate assets/creatures/medium/M1.json --seconds 120 --json
level=$(json_get out.txt "'completed' if j['end_reason'] == 'completed' else 'crashes at %.1f s' % j['flight_time_s']")
expect_status 0 "$FLYER" disturb assets/creatures/medium/M1.json --roll --torque 100 --no-render --out roll
path=$(json_get roll/roll_100Nm/metrics.json "j['path'].replace('_', ' ')")
row=$(grep '^| M1 |' table.md)
case "$row" in
"| M1 | $mass | "*" | $level | "*"| $path"*) ;;
*) fail "M1's row is not what flyer says (mass $mass, 120 s $level, roll $path): $row" ;;
esac
expect_status 0 "$FLYER" simulate assets/creatures/medium/M2.json --seconds 120 --launch-bank 2 --json
banked=$(json_get out.txt "'crashes at %.1f s' % j['flight_time_s'] if j['end_reason'] == 'crashed' else j['end_reason']")
grep -q "^| M2 | .* | $banked | [^|]* |\$" table.md || fail "M2's banked flight is not '$banked': $(cat table.md)"

# --check: the same table between the markers passes, a changed cell fails.
{ echo "text"; echo "<!-- summary begin -->"; cat table.md; echo "<!-- summary end -->"; } >doc.md
sed '/^$/d' doc.md >doc_trim.md
expect_status 0 $real_python "$ROOT/tools/results_tables.py" --flyer "$FLYER" --assets assets \
  --species medium --summary --check doc_trim.md
sed -i "s/^| M1 | $mass /| M1 | 9.999 /" doc_trim.md
expect_status 1 $real_python "$ROOT/tools/results_tables.py" --flyer "$FLYER" --assets assets \
  --species medium --summary --check doc_trim.md
contains out.txt "+| M1 | $mass"
# --lateral: a row per creature; the flapper's largest roll is flyer simulate --csv's, and
# --check names the one row a file lacks and passes those it holds among others.
expect_status 0 $real_python "$ROOT/tools/results_tables.py" --flyer "$FLYER" --assets assets \
  --species medium --lateral
cp out.txt lateral.md
[ "$(grep -c '^| M[1-4] |' lateral.md)" = 4 ] || fail "--lateral: not four rows: $(cat lateral.md)"
expect_status 0 "$FLYER" simulate assets/creatures/medium/M1.json --seconds 120 --csv m1.csv
roll=$($PY -c "
import csv, sys
sys.path.insert(0, '$ROOT/tools')
from results_tables import degrees
print(degrees(max(abs(float(r['roll_deg'])) for r in csv.DictReader(open('m1.csv')))))")
grep -qF "| M1 | $roll | " lateral.md || fail "--lateral: M1's largest roll is not $roll: $(cat lateral.md)"
grep -q "^| M2 | [^|]*° | crash at 3.9 s (largest roll [^|]*°) | crash at 3.9 s | crash at 3.9 s |$" lateral.md ||
  fail "--lateral: the glider's row: $(grep '^| M2 ' lateral.md)"
# (One call: the other rows found among a row of another creature prove the match.)
{ echo "| level-bred M9 | 1° | x | y | z |"; grep -v '^| M3 ' lateral.md; } >lacking.md
expect_status 1 $real_python "$ROOT/tools/results_tables.py" --flyer "$FLYER" --assets assets \
  --species medium --lateral --check lacking.md
[ "$(grep -c '^results_tables: not in' out.txt)" = 1 ] || fail "--check: $(cat out.txt)"
contains out.txt "not in lacking.md: | M3 |"
echo "results_tables: ok"

# tools/run_bests.py, which docs/RESULTS.md's run comparisons come from: one row per run and
# generation asked for that the run has, its mass and loading those of flyer info of that
# generation's best, its fitness that of stats.csv; a folder that is not a run is refused.
source "$(dirname "$0")/lib.sh"
expect_status 0 "$FLYER" evolve --species medium --population 25 --generations 2 --eval-seconds 1 \
  --seed 4 --threads 2 --out run --quiet
expect_status 0 $PY "$ROOT/tools/run_bests.py" --flyer "$FLYER" --at 0,2,7 run
cp out.txt table.md
[ "$(grep -c '^| run | [0-9]' table.md)" = 2 ] || fail "expected rows for generations 0 and 2: $(cat table.md)"
expect_status 0 "$FLYER" info run/best/gen_0002.json --json
mass=$(json_get out.txt 'round(j["mass_kg"], 2)')
loading=$(json_get out.txt 'round(j["wing_loading_g_cm2"], 3)')
fitness=$($PY -c "import csv; print('%.4f' % float(list(csv.DictReader(open('run/stats.csv')))[2]['best_fitness']))")
row=$(grep '^| run | 2 |' table.md)
$PY - "$row" "$mass" "$loading" "$fitness" <<'PY' || fail "generation 2's row is not its best's: $row (mass $mass, loading $loading, fitness $fitness)"
import sys
cells = [c.strip() for c in sys.argv[1].strip("|").split("|")]
mass, loading, fitness = float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
sys.exit(not (float(cells[2]) == fitness and float(cells[5]) == mass and float(cells[6]) == loading))
PY
expect_status 1 $PY "$ROOT/tools/run_bests.py" --flyer "$FLYER" nowhere
contains err.txt "nowhere/stats.csv"
echo ok

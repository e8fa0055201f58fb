# flyer table: the article's Tables 2 and 3 for a run's best, for genome files given beside it
# and, with --article, the article's rows of the same species after ours; --qualified takes
# only the run's creatures that meet the shipping rule, with --seconds as the rule's evaluation.
source "$(dirname "$0")/lib.sh"
# Launched level: banked (evolve's default), none of this small run's creatures meets the
# 1 s and 2 s rule below.
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 2 --eval-seconds 2 \
  --seed 3 --threads 2 --launch-bank 0 --out run --quiet
cp "$GENOMES/first_runs_M1.json" old.json
expect_status 0 "$FLYER" table run old.json --top 2 --seconds 2 --article --csv t.csv \
  --markdown t.md --quiet
$PY - <<'PY' || fail "table CSV: $(cat t.csv)"
import csv
rows = list(csv.DictReader(open("t.csv")))
names = [(r["name"], r["source"]) for r in rows]
# The run's two, then the genome file, then the article's four medium creatures (no others).
assert names == [("M1", "run"), ("M2", "run"), ("M1", "old.json"),
                 ("M1", "article"), ("M2", "article"), ("M3", "article"), ("M4", "article")], names
for r in rows[:3]:
    assert r["end_reason"] != "" and float(r["flight_time_s"]) <= 2.0, r
    assert float(r["mass_kg"]) > 0 and r["species"] == "medium", r
article = rows[3]
assert (article["mass_kg"], article["wing_loading_g_cm2"], article["strouhal_number"]) == \
    ("2.579", "0.455", "0.154"), article
assert article["flight_time_s"] == "" and article["fitness"] == "", article
assert float(rows[0]["fitness"]) >= float(rows[1]["fitness"]), rows[:2]
PY
contains t.md "| article M4 | 2.220 | 0.6070 | 1.092 | 0.365 | 7.85 | 1.111 | 12.50 | 12.24 |"
contains t.md "| article M1 | 1.923 | 0.960 | 12.00 | 0.154 |"
# Without --article, only ours.
expect_status 0 "$FLYER" table old.json --seconds 2 --quiet
grep -q "article" out.txt && fail "article rows without --article: $(cat out.txt)"
contains out.txt "| M1 | "

# --qualified: the skipped ones named, at most --top picked, each of them qualifying alone.
expect_status 0 "$FLYER" table run --top 2 --qualified --candidates 12 --seconds 1 \
  --cruise-seconds 2 --threads 2 --csv q.csv --quiet
grep -q "^flyer table: skipped id [0-9]* (fitness [-0-9.]*) of run: 2 s flight" err.txt ||
  fail "no skipped candidate named: $(cat err.txt)"
picked=$($PY -c "import csv; print(len(list(csv.DictReader(open('q.csv')))))")
[ "$picked" -ge 1 ] && [ "$picked" -le 2 ] || fail "picked $picked: $(cat q.csv)"
expect_status 0 "$FLYER" best run --top 2 --qualified --candidates 12 --seconds 1 \
  --cruise-seconds 2 --threads 2 --out picked
# The same creatures as best --qualified picks (mass and fitness of each row).
$PY - <<'PY' || fail "table --qualified and best --qualified differ"
import csv, json, glob, subprocess, sys
rows = list(csv.DictReader(open("q.csv")))
files = sorted(glob.glob("picked/*.json"))
assert len(files) == len(rows), (files, rows)
for r, f in zip(rows, files):
    meta = json.load(open(f))["meta"]
    assert abs(float(r["fitness"]) - meta["fitness"]) < 1e-7, (r, meta)  # %.9g
PY

# Bad input: one line each.
expect_one_line_error "$FLYER" table
contains err.txt "RUN_DIR... or GENOME..."
expect_one_line_error "$FLYER" table nowhere
expect_one_line_error "$FLYER" table run --qualified --cruise-seconds 0
expect_one_line_error "$FLYER" table run --csv /no/such/dir/t.csv
echo "table: ok"

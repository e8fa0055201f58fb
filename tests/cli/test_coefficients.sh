source "$(dirname "$0")/lib.sh"

expect_status 0 "$FLYER" coefficients --ar 7.25 --csv -
cp out.txt c.csv
[ "$(head -1 c.csv)" = "alpha_deg,cl,cd" ] || fail "header: $(head -1 c.csv)"
[ "$(wc -l <c.csv)" -eq 722 ] || fail "expected 721 rows from -180 to 180 in 0.5 steps"
$PY - c.csv <<'PYEOF' || fail "coefficient curve values"
import csv, sys
rows = {float(r["alpha_deg"]): (float(r["cl"]), float(r["cd"])) for r in csv.DictReader(open(sys.argv[1]))}
assert min(rows) == -180 and max(rows) == 180
assert abs(rows[-4.0][0]) < 1e-9, "zero lift at -4 deg"
assert abs(rows[90.0][0]) < 1e-9 and abs(rows[-90.0][0]) < 1e-9
assert abs(rows[90.0][1] - 2) < 1e-9 and abs(rows[-90.0][1] - 2) < 1e-9
assert all(cd >= 0.1 - 1e-12 for _, cd in rows.values())
assert abs(max(cl for cl, _ in rows.values()) - 1.6) < 0.01
PYEOF

expect_status 0 "$FLYER" coefficients --ar 5
contains out.txt "C_L,max"
# To a file, as --csv is everywhere else.
expect_status 0 "$FLYER" coefficients --ar 7.25 --csv c2.csv
cmp -s c.csv c2.csv || fail "--csv FILE and --csv - differ"
# The old bare flag still writes to stdout for one release, with a note.
expect_status 0 "$FLYER" coefficients --ar 7.25 --csv
cmp -s c.csv out.txt || fail "the deprecated bare --csv wrote something else"
contains err.txt "deprecated"
expect_one_line_error "$FLYER" coefficients --csv -
expect_one_line_error "$FLYER" coefficients --ar -1 --csv -
expect_one_line_error "$FLYER" coefficients --ar abc --csv -
echo ok

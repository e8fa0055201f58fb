source "$(dirname "$0")/lib.sh"

expect_status 0 "$FLYER" simulate "$CREATURES/small/flapper.json" --seconds 1 --out f.rec
expect_status 0 "$FLYER" export f.rec --csv f.csv
contains f.csv "time_s,com_x_m,com_y_m,com_z_m"
$PY - f.csv <<'PYEOF' || fail "export columns"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 201, len(rows)  # small species: dt = 0.005 s
assert abs(float(rows[-1]["time_s"]) - 1.0) < 1e-9
for col in ("tip_r_z_m", "tip_l_z_m", "pitch_deg", "forward_speed_m_s"):
    assert col in rows[0], col
# Symmetric flight: the wingtips mirror each other.
assert all(abs(float(r["tip_r_y_m"]) + float(r["tip_l_y_m"])) < 1e-4 for r in rows)
PYEOF

# Truncated and corrupted recordings: refused, and no CSV appears.
size=$(stat -c %s f.rec)
head -c $((size / 2)) f.rec >half.rec
expect_one_line_error "$FLYER" export half.rec --csv half.csv
contains err.txt "truncated"
[ -e half.csv ] && fail "a CSV was written from a truncated recording"
cp f.rec flip.rec
printf '\x55' | dd of=flip.rec bs=1 seek=$((size / 3)) conv=notrunc status=none
expect_one_line_error "$FLYER" export flip.rec --csv flip.csv
contains err.txt "checksum"
[ -e flip.csv ] && fail "a CSV was written from a corrupted recording"
echo "not a recording" >junk.rec
expect_one_line_error "$FLYER" export junk.rec --csv junk.csv
expect_one_line_error "$FLYER" export f.rec
expect_one_line_error "$FLYER" export missing.rec --csv m.csv
echo ok

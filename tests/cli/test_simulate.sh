source "$(dirname "$0")/lib.sh"
FLAPPER="$CREATURES/medium/flapper.json"

expect_status 0 "$FLYER" simulate "$FLAPPER" --seconds 2 --out f.rec --csv f.csv --json
cp out.txt s.json
for key in flight_time_s end_reason mean_speed_m_s v_mp_m_s altitude_start_m altitude_end_m; do
  json_get s.json "j['$key']" >/dev/null || fail "simulate --json has no $key"
done
[ "$(json_get s.json "j['end_reason']")" = completed ] || fail "flapper did not complete 2 s"
check "abs($(json_get s.json "j['flight_time_s']") - 2.0) < 1e-9" "flight time"
[ -s f.rec ] || fail "no recording"
# 2 s at the medium step of 0.01 s: 201 frames (launch + 200 steps) and a header.
[ "$(wc -l <f.csv)" -eq 202 ] || fail "csv rows: $(wc -l <f.csv)"

# export writes the same trajectories from the recording.
expect_status 0 "$FLYER" export f.rec --csv e.csv
cmp -s f.csv e.csv || fail "export differs from simulate --csv"

# Determinism: same genome, same bytes.
expect_status 0 "$FLYER" simulate "$FLAPPER" --seconds 2 --out g.rec
cmp -s f.rec g.rec || fail "two runs gave different recordings"

# Options: gravity off, wind, impulses, quick stepper, launch state.
expect_status 0 "$FLYER" simulate "$FLAPPER" --seconds 1 --no-gravity --wind 0,2,0 \
  --impulse torque:10:10:0,-10,0 --impulse force:20:1:0,0,5:world --stepper quick \
  --altitude 50 --speed 8 --json
check "abs($(json_get out.txt "j['altitude_start_m']") - 50) < 0.1" "--altitude"
# Each option changes what it should, against the same flight without it (trajectory CSVs).
base=(simulate "$FLAPPER" --seconds 1 --altitude 50)
expect_status 0 "$FLYER" "${base[@]}" --csv base.csv
opt_csv() { # opt_csv NAME OPTION...: the flight with the options, in NAME.csv
  local name="$1"
  shift
  expect_status 0 "$FLYER" "${base[@]}" "$@" --csv "$name.csv"
}
opt_csv nograv --no-gravity
opt_csv wind --wind 0,2,0
opt_csv torque --impulse torque:10:10:0,-10,0
opt_csv force --impulse force:20:1:0,0,50:world
opt_csv quick --stepper quick
opt_csv speed --speed 8
$PY - <<'PY' || fail "an option of simulate did not change what it should"
import csv
def rows(name):
    return list(csv.DictReader(open(name + ".csv")))
b = rows("base")
def at(rs, k, col):
    return float(rs[k][col])
# Gravity off: higher at the end. A side wind: the creature drifts sideways (y), the level
# flight does not. A pitch torque from step 10: the pitch differs from step 11 on, not before.
# An upward world force at step 20: the height differs from step 21 on, not before. The quick
# stepper: another flight. The launch speed: the first row's speed.
checks = {
    "--no-gravity": at(rows("nograv"), -1, "com_z_m") > at(b, -1, "com_z_m") + 1.0,
    "--wind": abs(at(rows("wind"), -1, "com_y_m")) > 0.05 and abs(at(b, -1, "com_y_m")) < 1e-6,
    "--impulse torque": at(rows("torque"), 10, "pitch_deg") == at(b, 10, "pitch_deg")
                        and abs(at(rows("torque"), 15, "pitch_deg") - at(b, 15, "pitch_deg")) > 0.1,
    "--impulse force": at(rows("force"), 20, "com_z_m") == at(b, 20, "com_z_m")
                       and at(rows("force"), 30, "com_z_m") > at(b, 30, "com_z_m"),
    "--stepper quick": rows("quick") != b,
    "--speed": abs(at(rows("speed"), 0, "speed_m_s") - 8) < 1e-6 and abs(at(b, 0, "speed_m_s") - 8) > 1,
}
bad = [k for k, ok in checks.items() if not ok]
print("options that did not act:", bad) if bad else None
raise SystemExit(1 if bad else 0)
PY

# A banked launch: the first row's roll is the bank (right wing down positive).
expect_status 0 "$FLYER" simulate "$FLAPPER" --seconds 0.1 --launch-bank 7.5 --csv -
check "abs(float([r for r in __import__('csv').DictReader(open('out.txt'))][0]['roll_deg']) - 7.5) < 1e-6" "--launch-bank"
expect_one_line_error "$FLYER" simulate "$FLAPPER" --seconds 0.1 --launch-bank 95
# --bank is the old spelling: it still works, with a note.
expect_status 0 "$FLYER" simulate "$FLAPPER" --seconds 0.1 --bank 7.5 --csv -
check "abs(float([r for r in __import__('csv').DictReader(open('out.txt'))][0]['roll_deg']) - 7.5) < 1e-6" "--bank"
contains err.txt "--bank is deprecated and goes in the next release: use --launch-bank"

# A crash is a result, not an error.
expect_status 0 "$FLYER" simulate "$CREATURES/medium/glider.json" --seconds 30 --json
[ "$(json_get out.txt "j['end_reason']")" = crashed ] || fail "glider from eq. (14) height should land"

# Bad input: one clear line, exit 2, existing output untouched.
cp f.rec keep.rec
expect_one_line_error "$FLYER" simulate "$FLAPPER" --seconds 0 --out keep.rec
expect_one_line_error "$FLYER" simulate "$FLAPPER" --seconds -3 --out keep.rec
expect_one_line_error "$FLYER" simulate "$FLAPPER" --seconds abc --out keep.rec
expect_one_line_error "$FLYER" simulate "$FLAPPER" --stepper magic --out keep.rec
expect_one_line_error "$FLYER" simulate "$FLAPPER" --wind 1,2 --out keep.rec
expect_one_line_error "$FLYER" simulate "$FLAPPER" --impulse torque:x:1:0,0,0 --out keep.rec
expect_one_line_error "$FLYER" simulate "$FLAPPER" --seconds 1 --out /nonexistent/dir/f.rec
expect_user_error "$FLYER" simulate "$GENOMES/bad/not_json.json" --out keep.rec
expect_one_line_error "$FLYER" simulate missing.json --out keep.rec
expect_one_line_error "$FLYER" simulate
cmp -s f.rec keep.rec || fail "a failed run changed an existing output"
ls -a | grep -q '\.tmp\.' && fail "temporary files left behind: $(ls -a)"
echo ok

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

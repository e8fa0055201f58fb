# Every option that cannot act is refused with one line saying where it acts; a movie starts
# where --at says; disturb's folder behaves as every other output.
source "$(dirname "$0")/lib.sh"
export LP_NUM_THREADS=2
G="$CREATURES/medium/flapper.json"
expect_status 0 "$FLYER" simulate "$G" --seconds 2 --out R.rec

# cannot_act OPTION CMD...: exit 2, one line "--OPTION: acts only with ...", nothing written.
cannot_act() {
  local option="$1"
  shift
  expect_one_line_error "$@"
  contains err.txt "$option: acts only with"
  [ -z "$(ls -A | grep -v -e '^R.rec$' -e '^out.txt$' -e '^err.txt$' -e '^run$')" ] ||
    fail "a refused command wrote: $(ls -A)"
}
cannot_act --fps "$FLYER" render R.rec --still s.png --fps 10
cannot_act --playback "$FLYER" render R.rec --still s.png --playback 0.5
cannot_act --crf "$FLYER" render R.rec --still s.png --crf 20
cannot_act --seconds "$FLYER" render R.rec --still s.png --seconds 1
cannot_act --crf "$FLYER" render R.rec --frames f --crf 20
cannot_act --preset "$FLYER" render R.rec --out m.webm --preset fast
cannot_act --fps "$FLYER" filmstrip R.rec --every 6 --fps 10 --out s.png
cannot_act --seconds "$FLYER" filmstrip R.rec --seconds 1 --out s.png
cannot_act --seconds "$FLYER" strouhal R.rec --seconds 5
cannot_act --playback "$FLYER" disturb "$G" --roll --no-render --playback 0.5 --out D
cannot_act --width "$FLYER" disturb "$G" --roll --no-render --width 320 --out D
cannot_act --points "$FLYER" power-curve "$G" --points 5
cannot_act --max-speed "$FLYER" power-curve "$G" --max-speed 30
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 1 --eval-seconds 1 \
  --seed 3 --threads 2 --quiet --out run
cannot_act --candidates "$FLYER" best run --candidates 3
cannot_act --cruise-seconds "$FLYER" best run --cruise-seconds 10
# ...and acts where it can.
expect_status 0 "$FLYER" render R.rec --still s.png --no-shadow --width 64 --height 64
expect_status 0 "$FLYER" filmstrip R.rec --playback 0.5 --fps 10 --count 2 --width 32 --height 32 --out s.png
expect_status 0 "$FLYER" filmstrip "$G" --seconds 1 --count 2 --width 32 --height 32 --out s.png
rm -f s.png

# Values that cannot act.
expect_one_line_error "$FLYER" simulate "$G" --seconds 1 --impulse torque:200:1:0,10,0
contains err.txt "--impulse: it starts at step 200 (2 s), after the flight's 100 steps (1 s)"
expect_one_line_error "$FLYER" converge "$G" --substeps 600
contains err.txt "--substeps: 600 is over 250: converge flies 4 times it, and 1000 is the most"
expect_one_line_error "$FLYER" converge "$G" --substeps 600 --flights 2
contains err.txt "--substeps: 600 is over 500"

# A movie starts at --at: its frames are the whole movie's from there on, camera included.
expect_status 0 "$FLYER" render R.rec --frames whole --fps 10 --width 96 --height 64
expect_status 0 "$FLYER" render R.rec --frames late --at 1 --seconds 0.5 --fps 10 --width 96 --height 64
[ "$(ls late | wc -l)" = 5 ] || fail "--at 1 --seconds 0.5 at 10 fps: $(ls late | wc -l) frames, expected 5"
for i in 0 1 2 3 4; do
  $PY - "whole/frame_0001$i.png" "late/frame_0000$i.png" <<'PY' || fail "late frame $i is not whole frame 1$i"
import sys, zlib
def pixels(path):  # the IDAT data: the tags (provenance) differ, the pixels must not
    b = open(path, "rb").read()
    at, out = 8, b""
    while at < len(b):
        n = int.from_bytes(b[at:at + 4], "big")
        if b[at + 4:at + 8] == b"IDAT":
            out += b[at + 8:at + 8 + n]
        at += 12 + n
    return zlib.decompress(out)
sys.exit(0 if pixels(sys.argv[1]) == pixels(sys.argv[2]) else 1)
PY
done
expect_one_line_error "$FLYER" render R.rec --out m.mp4 --at 2.5
contains err.txt "--at: 2.500 s is not within the recording (0 to 2.000 s)"
expect_one_line_error "$FLYER" render R.rec --out m.mp4 --at 1.5 --seconds 1
contains err.txt "is past the end of the recording"
rm -rf whole late

# disturb --out as every other output: a missing parent is refused, a failed run leaves
# nothing, and a rerun keeps the runs it does not repeat in metrics.json.
expect_one_line_error "$FLYER" disturb "$G" --roll --out a/b/D
contains err.txt "--out: a/b/D: the directory a/b does not exist"
expect_one_line_error "$FLYER" disturb nothere.json --roll --out D
[ ! -e D ] || fail "a failed disturb left D"
expect_status 0 "$FLYER" disturb "$G" --roll --torque 100,200 --no-render --after-steps 50 --out D --quiet
expect_status 0 "$FLYER" disturb "$G" --roll --torque 200,300 --no-render --after-steps 50 --out D --quiet
! grep -Eq '[0-9]\.[0-9]{5,}' out.txt || fail "disturb prints numbers no person writes: $(cat out.txt)"
[ "$(json_get D/metrics.json "[m['folder'] for m in j]")" = "['roll_100Nm', 'roll_200Nm', 'roll_300Nm']" ] ||
  fail "metrics.json after a rerun: $(json_get D/metrics.json "[m['folder'] for m in j]")"
echo ok

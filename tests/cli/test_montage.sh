source "$(dirname "$0")/lib.sh"
# flyer montage: several flights tiled in one movie, time-synchronised (issue 14).
export LP_NUM_THREADS=2
REC="$ROOT/tests/data/golden_flight.rec"  # 1 s
expect_status 0 "$FLYER" simulate "$GENOMES/first_runs_S1.json" --seconds 0.5 --out s1.rec
expect_status 0 "$FLYER" simulate "$CREATURES/medium/M1.json" --seconds 1.5 --out m1.rec
expect_status 0 "$FLYER" montage "$REC" s1.rec m1.rec --out m.mp4 --width 320 --height 240 \
  --labels "golden,S1,M1" --no-shadow
contains out.txt "3 flights in 2x2 tiles, 45 frames at 30 fps"
# The movie lasts as long as the longest flight.
d=$(ffprobe -v error -show_entries format=duration -of csv=p=0 m.mp4)
[ "$d" = "1.500000" ] || fail "m.mp4 lasts $d s, expected 1.5 (the longest flight)"
[ "$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 m.mp4)" = "320,240" ] ||
  fail "m.mp4 is not 320x240"
# Three tiles show a flight, the fourth is empty; each tile's top-left corner holds its own
# label (other labels change that corner of each tile, and only there).
expect_status 0 "$FLYER" montage "$REC" s1.rec m1.rec --out other.mp4 --width 320 --height 240 \
  --labels "WWWWWWW,MMMMMMMM,XX" --no-shadow
ffmpeg -loglevel error -y -sseof -0.1 -i m.mp4 -frames:v 1 -f rawvideo -pix_fmt rgb24 last.rgb
ffmpeg -loglevel error -y -sseof -0.1 -i other.mp4 -frames:v 1 -f rawvideo -pix_fmt rgb24 other.rgb
$PY - <<'PY' || fail "montage tiles"
data = open("last.rgb", "rb").read()
W, H = 320, 240
def px(x, y):
    i = 3 * (y * W + x)
    return data[i:i + 3]
def tile(c, r):
    return [px(x, y) for y in range(r * 120 + 30, r * 120 + 120, 3) for x in range(c * 160, c * 160 + 160, 3)]
for c, r in [(0, 0), (1, 0), (0, 1)]:
    assert len(set(tile(c, r))) > 40, ("tile", c, r, "looks empty")
empty = tile(1, 1)
# Uniform dark grey, give or take H.264's rounding near the tile's edges.
assert len(set(empty)) <= 8 and max(max(abs(v - 40) for v in p) for p in empty) <= 12, \
    ("the fourth tile is not empty", sorted(set(empty))[:10])
other = open("other.rgb", "rb").read()
def differs(x0, x1, y0, y1):
    return sum(abs(data[i] - other[i]) > 40 for y in range(y0, y1) for x in range(x0, x1)
               for i in range(3 * (y * W + x), 3 * (y * W + x) + 3))
for c, r in [(0, 0), (1, 0), (0, 1)]:
    assert differs(c * 160, c * 160 + 100, r * 120, r * 120 + 20) > 20, ("label", c, r)
    assert differs(c * 160, c * 160 + 160, r * 120 + 30, r * 120 + 120) == 0, ("not only the label", c, r)
PY
expect_status 0 "$FLYER" info m.mp4
contains out.txt "golden, S1, M1"
contains out.txt "montage 2x2"

# Bad input: one line, exit 2, no movie left.
expect_one_line_error "$FLYER" montage --out x.mp4
expect_one_line_error "$FLYER" montage "$REC" s1.rec m1.rec --out x.mp4 --grid 1x2
expect_one_line_error "$FLYER" montage "$REC" --out x.mp4 --grid 2by2
expect_one_line_error "$FLYER" montage "$REC" s1.rec --out x.mp4 --labels "only one"
expect_one_line_error "$FLYER" montage "$GENOMES/first_runs_S1.json" --out x.mp4
expect_one_line_error "$FLYER" montage "$REC" --out x.mkv
head -c 100 "$REC" >cut.rec
expect_one_line_error "$FLYER" montage cut.rec --out x.mp4
ls -a | grep -q '^x\.\|\.tmp\.' && fail "a refused montage left a file: $(ls -a)"
echo ok

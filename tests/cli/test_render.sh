source "$(dirname "$0")/lib.sh"
FLAPPER="$CREATURES/medium/flapper.json"
REC="$ROOT/tests/data/golden_flight.rec"
export LP_NUM_THREADS=2

probe() {  # probe FILE ENTRY: one ffprobe value of the video stream
  ffprobe -v error -select_streams v:0 -count_frames -show_entries "stream=$2" -of default=nw=1:nk=1 "$1"
}

# From a genome: simulate, then an MP4 exactly S x F frames long.
expect_status 0 "$FLYER" render "$FLAPPER" --seconds 2 --fps 25 --width 320 --height 240 --out m.mp4
contains err.txt "renderer: llvmpipe"
[ "$(probe m.mp4 codec_name)" = h264 ] || fail "codec: $(probe m.mp4 codec_name)"
[ "$(probe m.mp4 pix_fmt)" = yuv420p ] || fail "pix_fmt: $(probe m.mp4 pix_fmt)"
[ "$(probe m.mp4 width)x$(probe m.mp4 height)" = 320x240 ] || fail "size"
[ "$(probe m.mp4 nb_read_frames)" = 50 ] || fail "frames: $(probe m.mp4 nb_read_frames)"
check "abs(float('$(probe m.mp4 duration)') - 2.0) < 1e-6" "duration $(probe m.mp4 duration)"
check "'$(probe m.mp4 r_frame_rate)' == '25/1'" "frame rate"
# +faststart: the index (moov) comes before the media data (mdat).
$PY -c "import sys; b=open('m.mp4','rb').read(); sys.exit(0 if 0 < b.find(b'moov') < b.find(b'mdat') else 1)" \
  || fail "moov is not before mdat"

# From a recording, PNG frames and a still; rendering twice gives identical bytes.
expect_status 0 "$FLYER" render "$REC" --seconds 0.4 --fps 10 --width 160 --height 120 --frames f1
expect_status 0 "$FLYER" render "$REC" --seconds 0.4 --fps 10 --width 160 --height 120 --frames f2
[ "$(ls f1 | tr '\n' ' ')" = "frame_00000.png frame_00001.png frame_00002.png frame_00003.png " ] \
  || fail "frame names: $(ls f1)"
for f in f1/*.png; do cmp -s "$f" "f2/$(basename "$f")" || fail "$f differs between two renders"; done
$PY -c "import struct; b=open('f1/frame_00000.png','rb').read(24); assert b[:8]==b'\x89PNG\r\n\x1a\n'; assert struct.unpack('>II', b[16:24]) == (160, 120)" \
  || fail "frame_00000.png is not a 160x120 PNG"
expect_status 0 "$FLYER" render "$REC" --still s1.png --at 0.5 --width 200 --height 150
expect_status 0 "$FLYER" render "$REC" --still s2.png --at 0.5 --width 200 --height 150
cmp -s s1.png s2.png || fail "two stills differ"

# Odd sizes are rounded down for H.264, with a warning.
expect_status 0 "$FLYER" render "$REC" --seconds 0.2 --width 161 --height 121 --out odd.mp4
contains err.txt "warning"
[ "$(probe odd.mp4 width)x$(probe odd.mp4 height)" = 160x120 ] || fail "odd size not rounded"

# Film strip and line-up.
expect_status 0 "$FLYER" filmstrip "$REC" --every 20 --count 4 --width 100 --height 100 --out strip.png
$PY -c "import struct; b=open('strip.png','rb').read(24); assert struct.unpack('>II', b[16:24]) == (4*100+3*4, 100)" \
  || fail "strip size"
expect_status 0 "$FLYER" lineup "$CREATURES/small/flapper.json" "$CREATURES/medium/flapper.json" \
  "$CREATURES/heavy/flapper.json" --width 600 --height 240 --out lineup.png
$PY -c "import struct; b=open('lineup.png','rb').read(24); assert struct.unpack('>II', b[16:24]) == (600, 240)" \
  || fail "lineup size"
# The panels and creatures asked for: each of the strip's four panels holds the creature (its
# membrane's tan) in another pose, between uniform 4-pixel gaps, and the line-up shows its three
# creatures apart.
/usr/bin/python3 - strip.png lineup.png <<'PY' || fail "the strip's panels or the line-up's creatures are not all there"
import sys
import matplotlib.image as mi
import numpy as np
def rgb(path):
    return (mi.imread(path)[..., :3] * 255).astype(int)
def membrane(a):
    return (a[..., 0] - a[..., 2] > 60) & (a[..., 0] > a[..., 1])
s = rgb(sys.argv[1])
panels = [s[:, k * 104:k * 104 + 100] for k in range(4)]
assert all(membrane(p).sum() > 20 for p in panels), [int(membrane(p).sum()) for p in panels]
assert all(np.abs(panels[i] - panels[j]).sum() > 0 for i in range(4) for j in range(i + 1, 4))
for k in range(3):
    gap = s[:, k * 104 + 100:k * 104 + 104]
    assert (gap == gap[0, 0]).all(), ("gap", k)
# The line-up's creatures: the runs of columns holding membrane, apart by more than 8 pixels.
cols = membrane(rgb(sys.argv[2])).any(axis=0)
runs, last = 0, -100
for x in np.flatnonzero(cols):
    runs += x - last > 8
    last = x
assert runs == 3, ("creatures in the line-up", runs)
PY
expect_one_line_error "$FLYER" filmstrip "$REC" --every 50 --count 10 --out strip2.png
[ -e strip2.png ] && fail "a failed strip left a file"

# Bad input: one clear line, exit 2, nothing left under the output name.
head -c 30000 "$REC" >cut.rec
expect_one_line_error "$FLYER" render cut.rec --out cut.mp4
contains err.txt "truncated"
expect_one_line_error "$FLYER" render "$REC" --out /nonexistent/dir/m.mp4
expect_one_line_error "$FLYER" render "$REC" --seconds 0 --out z.mp4
expect_one_line_error "$FLYER" render "$REC" --width 0 --out z.mp4
expect_one_line_error "$FLYER" render "$REC" --height 0 --out z.mp4
expect_one_line_error "$FLYER" render "$REC" --fps -5 --out z.mp4
expect_one_line_error "$FLYER" render "$REC" --camera drone --out z.mp4
expect_one_line_error "$FLYER" render "$REC" --aa super --out z.mp4
expect_one_line_error "$FLYER" render "$REC" --seconds 5 --out z.mp4
contains err.txt "past the end"
expect_one_line_error "$FLYER" render "$REC" --still z.png --at 3
expect_one_line_error "$FLYER" render "$REC"
expect_one_line_error "$FLYER" lineup --out z.png
for f in cut.mp4 z.mp4 z.png; do [ -e "$f" ] && fail "$f was left behind"; done
ls -a | grep -q '\.tmp\.' && fail "temporary files left: $(ls -a)"
echo ok

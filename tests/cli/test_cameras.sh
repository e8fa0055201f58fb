source "$(dirname "$0")/lib.sh"
# The cameras through the command line: the moving ones (chase, side, top, front) keep the
# creature in the middle of the frame at its distance as it flies 4 s on; the fixed one stays
# where it started, so the creature shrinks to a few pixels. The creature's pixels are its
# orange membranes and its dark body, read back from the stills.
export LP_NUM_THREADS=1
expect_status 0 "$FLYER" simulate "$CREATURES/medium/M1.json" --seconds 5 --out m1.rec
for camera in chase side top front fixed; do
  for t in 0.5 4; do
    expect_status 0 "$FLYER" render m1.rec --still "${camera}_$t.png" --at "$t" --camera "$camera" \
      --width 320 --height 240 --no-hud
  done
done
$PY - "$ROOT/tests/cli" <<'PY' || fail "the cameras do not follow the creature as they should"
import sys
sys.path.insert(0, sys.argv[1])
from png_pixels import read_rgb

def creature(path):
    """(pixel count, centre x, centre y) of the membranes' orange and the body's near-black."""
    pts = [(x, y) for y, row in enumerate(read_rgb(path)) for x, (r, g, b) in enumerate(row)
           if (r > 180 and 110 < g < 200 and b < 120 and r - b > 100) or max(r, g, b) < 45]
    n = len(pts)
    return n, sum(p[0] for p in pts) / max(n, 1), sum(p[1] for p in pts) / max(n, 1)

for camera in ["chase", "side", "top", "front"]:
    (n0, x0, y0), (n1, x1, y1) = creature(f"{camera}_0.5.png"), creature(f"{camera}_4.png")
    print(camera, (n0, round(x0), round(y0)), (n1, round(x1), round(y1)))
    assert n0 > 10 and n1 > 10, (camera, "no creature in the frame", n0, n1)
    for x, y in [(x0, y0), (x1, y1)]:
        assert abs(x - 160) < 30 and abs(y - 120) < 30, (camera, "the creature left the middle", x, y)
    assert n1 > 0.5 * n0, (camera, "the camera fell behind", n0, n1)
(n0, _, _), (n1, _, _) = creature("fixed_0.5.png"), creature("fixed_4.png")
print("fixed", n0, n1)
assert n0 > 10 and n1 < 0.25 * n0, ("the fixed camera moved with the creature", n0, n1)
PY
cmp -s chase_4.png side_4.png && fail "chase and side draw the same frame"
echo "cameras: ok"

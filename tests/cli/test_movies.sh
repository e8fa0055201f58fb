source "$(dirname "$0")/lib.sh"
# Movies that show what a flyer does (issue 14): playback speed, the wingbeat warning, the
# containers by extension (each played in headless Chromium), provenance, bad input.
export LP_NUM_THREADS=2
REC="$ROOT/tests/data/golden_flight.rec"  # 1 s of the medium flapper
size=(--width 320 --height 240)

# --playback 0.5 doubles the frames: the movie lasts seconds / playback.
expect_status 0 "$FLYER" render "$REC" --out normal.mp4 "${size[@]}"
expect_status 0 "$FLYER" render "$REC" --out slow.mp4 "${size[@]}" --playback 0.5
contains out.txt "1.00 s of flight at playback 0.5 (2.00 s)"
frames() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
[ "$(frames normal.mp4)" = 30 ] || fail "normal.mp4 has $(frames normal.mp4) frames, expected 30"
[ "$(frames slow.mp4)" = 60 ] || fail "slow.mp4 has $(frames slow.mp4) frames, expected 60"

# A film strip at a playback shows that movie's consecutive frames: every playback / fps s.
expect_status 0 "$FLYER" filmstrip "$REC" --playback 0.5 --fps 30 --count 4 --start 10 --out strip.png
contains out.txt "4 images every 0.01667 s (playback 0.5 at 30 fps)"
expect_one_line_error "$FLYER" filmstrip "$REC" --playback 0.5 --every 3 --out strip2.png
expect_one_line_error "$FLYER" filmstrip "$REC" --playback 10 --count 8 --out strip2.png
[ -e strip2.png ] && fail "a refused strip left a file"

# The warning: S1 beats at 20 Hz, too fast for 30 frames/s; H1 at about 1 Hz is not.
expect_status 0 "$FLYER" render "$GENOMES/first_runs_S1.json" --seconds 0.2 --out s1.mp4 "${size[@]}"
contains err.txt "S1 beats at 20 Hz: use --playback 0.1 or lower to see the wingbeat"
expect_status 0 "$FLYER" render "$GENOMES/first_runs_S1.json" --seconds 0.2 --out s1.mp4 "${size[@]}" --playback 0.1
grep -q "beats at" err.txt && fail "a warning at --playback 0.1: $(cat err.txt)"
expect_status 0 "$FLYER" render "$CREATURES/heavy/H1.json" --seconds 0.2 --out h1.mp4 "${size[@]}"
grep -q "beats at" err.txt && fail "a warning for the heavy creature: $(cat err.txt)"

# Containers by extension, with the codec, size and frame count ffprobe reads back.
for ext in webm gif; do
  expect_status 0 "$FLYER" render "$REC" --out "slow.$ext" "${size[@]}" --playback 0.5 --no-shadow
done
probe() { ffprobe -v error -select_streams v:0 -show_entries stream=codec_name,width,height -of csv=p=0 "$1"; }
[ "$(probe slow.mp4)" = "h264,320,240" ] || fail "slow.mp4: $(probe slow.mp4)"
[ "$(probe slow.webm)" = "vp9,320,240" ] || fail "slow.webm: $(probe slow.webm)"
[ "$(probe slow.gif)" = "gif,320,240" ] || fail "slow.gif: $(probe slow.gif)"
for ext in webm gif; do
  [ "$(frames "slow.$ext")" = 60 ] || fail "slow.$ext has $(frames "slow.$ext") frames, expected 60"
done

# Each plays in headless Chromium from a file:// page: duration and size read back through
# <video> and <img>.
if command -v chromium >/dev/null; then
  cat >page.html <<'HTML'
<!doctype html><html><body>
<video id="mp4" src="slow.mp4" preload="auto" muted></video>
<video id="webm" src="slow.webm" preload="auto" muted></video>
<img id="gif" src="slow.gif">
<pre id="out">pending</pre>
<script>
const results = {};
function done() {
  if (Object.keys(results).length === 3)
    // In a fixed order: the two videos report in whichever order they load.
    document.getElementById("out").textContent =
        "RESULT " + JSON.stringify({gif: results.gif, mp4: results.mp4, webm: results.webm});
}
for (const id of ["mp4", "webm"]) {
  const v = document.getElementById(id);
  v.addEventListener("loadedmetadata", () => {
    results[id] = {duration: v.duration, width: v.videoWidth, height: v.videoHeight}; done(); });
  v.addEventListener("error", () => { results[id] = {error: v.error ? v.error.code : -1}; done(); });
}
const g = document.getElementById("gif");
const gif = () => { results.gif = {width: g.naturalWidth, height: g.naturalHeight}; done(); };
if (g.complete) gif(); else { g.addEventListener("load", gif);
  g.addEventListener("error", () => { results.gif = {error: 1}; done(); }); }
</script></body></html>
HTML
  # A profile of its own (a second Chromium on one profile hands its page to the first and
  # prints nothing) and no background networking (this machine's closed network).
  timeout 120 chromium --headless --no-sandbox --disable-gpu --allow-file-access-from-files \
    --user-data-dir="$PWD/chromium-profile" --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync \
    --virtual-time-budget=10000 --dump-dom "file://$PWD/page.html" 2>chromium.err >dom.txt
  got=$(sed -n 's/.*RESULT \(.*\)<\/pre>.*/\1/p' dom.txt)
  want='{"gif":{"width":320,"height":240},"mp4":{"duration":2,"width":320,"height":240},"webm":{"duration":2,"width":320,"height":240}}'
  [ "$got" = "$want" ] ||
    fail "Chromium read back: ${got:-nothing} (expected $want); $(grep -v 'dbus\|gcm\|GPU' chromium.err | tail -3)"
else
  fail "chromium is missing (tools/bootstrap.sh installs it)"
fi

# Provenance: MP4, WebM and PNG carry the creature, the genome's hash, the version and the
# render options; flyer info prints them.
expect_status 0 "$FLYER" render "$REC" --still still.png --at 0.5 "${size[@]}"
for f in slow.mp4 slow.webm slow.gif still.png; do
  expect_status 0 "$FLYER" info "$f" --json
  [ "$(json_get out.txt 'j["flyer_creature"]')" = medium-flapper ] || fail "$f: creature"
  [ "$(json_get out.txt 'len(j["flyer_genome_fnv1a"])')" = 16 ] || fail "$f: genome hash"
  version=$("$FLYER" --version | sed 's/^flyer //')
  [ "$(json_get out.txt 'j["flyer_version"]')" = "$version" ] || fail "$f: version"
done
# The PNG's chunks are well formed: each CRC-32 matches (what a strict reader checks).
$PY - still.png <<'PY' || fail "still.png has a bad chunk"
import struct, sys, zlib
b = open(sys.argv[1], "rb").read()
at, kinds = 8, []
while at < len(b):
    n, kind = struct.unpack(">I4s", b[at:at + 8])
    crc, = struct.unpack(">I", b[at + 8 + n:at + 12 + n])
    assert zlib.crc32(b[at + 4:at + 8 + n]) == crc, kind
    kinds.append(kind)
    at += 12 + n
assert kinds[0] == b"IHDR" and kinds[-1] == b"IEND" and kinds.count(b"tEXt") == 5, kinds
PY
expect_status 0 "$FLYER" info slow.webm
contains out.txt "playback 0.5"
contains out.txt "shadow off"
expect_status 0 "$FLYER" info still.png
contains out.txt "still at t = 0.5 s"
expect_status 0 "$FLYER" filmstrip "$REC" --out strip.png --count 3 --every 5 --width 64 --height 64
expect_status 0 "$FLYER" info strip.png
contains out.txt "film strip of 3 panels 64x64, every 5 steps from step 0"

# Bad input: one line, exit 2, nothing left behind.
for p in 0 -1 10.5 abc; do
  expect_one_line_error "$FLYER" render "$REC" --out bad.mp4 "${size[@]}" --playback "$p"
done
expect_one_line_error "$FLYER" render "$REC" --out bad.avi "${size[@]}"
contains err.txt ".mp4, .webm or .gif"
expect_one_line_error "$FLYER" batch-render --runs nowhere --out b --playback 11
ls -a | grep -q '^bad\.\|\.tmp\.' && fail "a refused render left a file: $(ls -a)"
printf 'not a png' >fake.png
expect_one_line_error "$FLYER" info fake.png
# A GIF cut short, and one without flyer's comment.
head -c 2000 slow.gif >cut.gif
expect_one_line_error "$FLYER" info cut.gif
contains err.txt "truncated GIF"
ffmpeg -v error -f lavfi -i color=c=red:s=16x16:d=0.2 -r 10 plain.gif
expect_one_line_error "$FLYER" info plain.gif
contains err.txt "no flyer provenance tags"
echo ok

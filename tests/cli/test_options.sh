source "$(dirname "$0")/lib.sh"
# The option tables: ranges and kinds checked when parsing, required options named with what
# they want, deprecated spellings accepted with a note, and options refused where they cannot act.
REC="$ROOT/tests/data/golden_flight.rec"

# A flight option with a recording (flown already) changes nothing, so it is refused.
expect_one_line_error "$FLYER" render "$REC" --speed 0.25 --still s.png
contains err.txt "--speed: $REC is a recording, flown already"
[ ! -e s.png ] || fail "a still was written despite the refused option"
expect_one_line_error "$FLYER" strouhal "$REC" --no-gravity
expect_one_line_error "$FLYER" filmstrip "$REC" --substeps 4 --out f.png
# ... and taken with a genome.
expect_status 0 "$FLYER" render "$CREATURES/medium/M1.json" --seconds 0.2 --speed 5 --still g.png \
  --width 64 --height 48

# Numbers: kind and range, each written once in the table.
expect_one_line_error "$FLYER" render "$REC" --fps abc --still s.png
contains err.txt '--fps: "abc" is not a whole number'
expect_one_line_error "$FLYER" render "$REC" --width 8 --still s.png
contains err.txt "--width: 8 is out of range [16, 8192]"
expect_one_line_error "$FLYER" simulate "$CREATURES/medium/M1.json" --seconds 1e9
contains err.txt "--seconds"

# Required options say what they want.
expect_one_line_error "$FLYER" evolve --species small --generations 1
contains err.txt "--out: required (a new run directory, or --resume DIR)"
expect_one_line_error "$FLYER" export "$REC"
contains err.txt "--csv, --npz, --gltf or --viewer: required (where to write the flight)"

# One name per idea: --threads; the old spellings work for one release with a note.
expect_status 0 "$FLYER" render "$REC" --render-threads 1 --still old.png --at 0.5 --width 64 --height 48
contains err.txt "--render-threads is deprecated"
expect_status 0 "$FLYER" render "$REC" --threads 1 --still new.png --at 0.5 --width 64 --height 48
cmp -s old.png new.png || fail "--render-threads and --threads gave different stills"
expect_one_line_error "$FLYER" render "$REC" --threads 1 --render-threads 1 --still s.png
# Film strips take --width and --height like every other picture; --size is the old spelling.
expect_status 0 "$FLYER" filmstrip "$REC" --count 2 --size 40 --out a.png
contains err.txt "--size is deprecated"
# One name per idea: report's creatures at once are --threads (--jobs before), as batch-render's.
expect_status 0 "$FLYER" report --help
contains out.txt "--threads"
! grep -- "--jobs" out.txt | grep -qv Deprecated || fail "report --help offers --jobs as a name of its own"
# --launch-bank everywhere a creature is launched.
for cmd in simulate render filmstrip strouhal converge qualify evolve; do
  expect_status 0 "$FLYER" "$cmd" --help
  contains out.txt "--launch-bank"
done
expect_status 0 "$FLYER" filmstrip "$REC" --count 2 --width 40 --height 40 --out b.png
cmp -s a.png b.png || fail "--size 40 and --width 40 --height 40 differ"
echo ok

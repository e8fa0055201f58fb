# faults.sh FLYER ROOT: a full disk (a 512 KB tmpfs) and a read-only output folder. Each
# command ends with one line naming the file, exit 2, and what was there before is neither
# lost nor truncated; no temporary file is left. Needs root for mount (skipped otherwise,
# saying so).
source "$(cd "$(dirname "$0")/../cli" && pwd)/lib.sh"
export LP_NUM_THREADS=1
FLAPPER="$CREATURES/medium/flapper.json"
mkdir -p disk
if ! mount -t tmpfs -o size=512k tmpfs disk 2>/dev/null; then
  echo "faults: SKIPPED (cannot mount a tmpfs here: needs root)"
  exit 77 # CTest's SKIP_RETURN_CODE: reported as skipped, never as passed
fi
trap 'umount "$WORK/disk" 2>/dev/null; rm -rf "$WORK"' EXIT

# What a user has: a recording, a run and a genome, each checked after every failure.
expect_status 0 "$FLYER" simulate "$FLAPPER" --seconds 0.2 --out disk/flight.rec
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 1 --eval-seconds 0.2 \
  --seed 1 --threads 1 --quiet --out disk/run
cp "$FLAPPER" disk/genome.json
snapshot() { (cd disk && find . -type f -exec sha256sum {} + | sort -k2) >"$1"; }
snapshot before.txt
cases=0

# fault NAME CMD...: CMD fails with one line naming a file under disk/, exit 2, and every
# file that was there is as it was, with nothing added.
fault() {
  local name="$1"
  shift
  expect_one_line_error "$@"
  grep -q "disk/" err.txt || fail "$name: the message names no file: $(cat err.txt)"
  snapshot after.txt
  cmp -s before.txt after.txt || { diff before.txt after.txt; fail "$name: files changed"; }
  cases=$((cases + 1))
  echo "  $name: $(cat err.txt)"
}

echo "full disk:"
head -c $((1024 * 1024)) /dev/zero >disk/filler 2>/dev/null  # fills it, then is removed
rm -f disk/filler
head -c $(( $(df -k --output=avail disk | tail -n 1) * 1024 - 8192 )) /dev/zero >disk/filler 2>/dev/null
snapshot before.txt
fault "simulate over a recording" "$FLYER" simulate "$FLAPPER" --seconds 3 --out disk/flight.rec
fault "a new recording" "$FLYER" simulate "$FLAPPER" --seconds 3 --out disk/new.rec
fault "a movie" "$FLYER" render disk/flight.rec --width 320 --height 240 --out disk/m.mp4
fault "PNG frames" "$FLYER" render disk/flight.rec --width 320 --height 240 --frames disk/frames
fault "a resumed run" "$FLYER" evolve --resume disk/run --generations 3 --threads 1 --quiet
fault "export" "$FLYER" export disk/flight.rec --csv disk/flight.csv

echo "read-only folder:"
rm -f disk/filler
snapshot before.txt
mount -o remount,ro disk
fault "simulate" "$FLYER" simulate "$FLAPPER" --seconds 0.2 --out disk/flight.rec
fault "a movie" "$FLYER" render disk/flight.rec --width 64 --height 48 --out disk/m.mp4
fault "a resumed run" "$FLYER" evolve --resume disk/run --generations 2 --threads 1 --quiet
fault "a new run" "$FLYER" evolve --species medium --grid 5x5 --generations 1 --out disk/run2
mount -o remount,rw disk
echo "faults: $cases cases, no data lost"

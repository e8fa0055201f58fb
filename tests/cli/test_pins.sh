# Pinned results (tools/pins.sh): a kept checkpoint of docs/results resumed, a new seeded run
# and each shipped creature's first 2 s must give the fingerprints of tests/data/pins.txt. A
# consistent change in random-number use, selection order or the physics passes every
# two-runs-agree test but fails here, until tools/pins.sh FLYER --update remakes the pins in
# the same commit (whose message says why they moved).
source "$(dirname "$0")/lib.sh"
bash "$ROOT/tools/pins.sh" "$FLYER" >pins.txt || fail "tools/pins.sh failed"
diff "$ROOT/tests/data/pins.txt" pins.txt ||
  fail "results moved from tests/data/pins.txt (remake with tools/pins.sh FLYER --update, saying why)"
echo "pins: $(wc -l <pins.txt) fingerprints as pinned"

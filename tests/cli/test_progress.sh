# What a new user meets (issue 13): flyer help CMD, flyer --version, and progress off a
# terminal: evolve, batch-render, table and disturb print a line per item on stderr (as Slurm
# logs them), --quiet silences them and leaves stdout as it was.
source "$(dirname "$0")/lib.sh"
export LP_NUM_THREADS=2
FLAPPER="$CREATURES/medium/flapper.json"

expect_status 0 "$FLYER" help render
cp out.txt help1.txt
expect_status 0 "$FLYER" render --help
cmp -s help1.txt out.txt || fail "flyer help render differs from flyer render --help"
contains out.txt "--camera"
expect_user_error "$FLYER" help nosuchcommand
expect_status 0 "$FLYER" --version
grep -Eq '^flyer [0-9]+\.[0-9]+\.[0-9]+' out.txt || fail "--version: $(cat out.txt)"
if git -C "$ROOT" rev-parse --git-dir >/dev/null 2>&1; then
  contains out.txt "(git $(git -C "$ROOT" rev-parse --short=7 HEAD | cut -c1-7)"
fi
expect_status 0 "$FLYER" help
contains out.txt "Exit status: 0 done, 1 internal error, 2 bad input"

# quiet_and_loud NAME CMD...: runs CMD with and without --quiet; the loud run must print
# "NAME:" lines on stderr, the quiet one nothing, and both the same stdout.
quiet_and_loud() {
  local name="$1"
  shift
  expect_status 0 "$@"
  grep -q "^$name: " err.txt || { cat err.txt; fail "$name printed no progress line off a terminal"; }
  cp out.txt loud.txt
  expect_status 0 "$@" --quiet
  [ -s err.txt ] && { cat err.txt; fail "$name --quiet printed on stderr"; }
  cmp -s loud.txt out.txt || fail "$name --quiet changed stdout"
}
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 1 --eval-seconds 0.5 \
  --seed 2 --threads 1 --out run
grep -q "^gen 1/1" err.txt || fail "evolve printed no generation line: $(cat err.txt)"
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 1 --eval-seconds 0.5 \
  --seed 2 --threads 1 --out run-quiet --quiet
[ -s err.txt ] && fail "evolve --quiet printed: $(cat err.txt)"
quiet_and_loud table "$FLYER" table run --top 2 --seconds 1
[ "$(grep -c '^table: ' <(expect_status 0 "$FLYER" table run --top 2 --seconds 1; cat err.txt))" = 2 ] \
  || fail "table: expected a line per creature"
rm -rf d1
quiet_and_loud disturb "$FLYER" disturb "$FLAPPER" --roll --torque 100,200 --settle 0.2 \
  --after-steps 20 --no-render --out d1
grep -c "^disturb: " <("$FLYER" disturb "$FLAPPER" --roll --torque 100,200 --settle 0.2 \
  --after-steps 20 --no-render --out d2 2>&1 >/dev/null) | grep -qx 2 || fail "disturb: a line per run"
expect_status 0 "$FLYER" batch-render run --top 2 --seconds 0.2 --width 64 --height 48 --out b1
contains err.txt "batch-render: creature 1/2"
contains err.txt "batch-render: creature 2/2"
expect_status 0 "$FLYER" batch-render run --top 2 --seconds 0.2 --width 64 --height 48 --out b2 --quiet
[ -s err.txt ] && fail "batch-render --quiet printed: $(cat err.txt)"
echo ok

# interrupt.sh FLYER ROOT [TRIES]: a render and an export interrupted (SIGINT, SIGTERM) at a
# random moment exit 130 or 143 and leave no temporary file or folder, and an existing output
# they would have replaced is as it was. Each kind of interruption must land at least once
# before the command finishes, else the test fails: a pass that interrupted nothing proves
# nothing.
source "$(cd "$(dirname "$0")/../cli" && pwd)/lib.sh"
tries="${3:-4}"
export LP_NUM_THREADS=1
expect_status 0 "$FLYER" simulate "$CREATURES/medium/flapper.json" --seconds 30 --out R.rec
echo "an earlier movie" >existing.mp4
echo "an earlier model" >existing.glb
cp existing.mp4 keep.mp4
cp existing.glb keep.glb

# interrupt SIGNAL SECONDS CMD...: starts CMD, sends SIGNAL after SECONDS, sets $status.
interrupt() {
  local sig="$1" after="$2"
  shift 2
  # With job control on, the background command does not start with SIGINT ignored, as a
  # script's background jobs otherwise do.
  set -m
  "$@" >/dev/null 2>err.txt &
  local pid=$!
  set +m
  sleep "$after"
  kill "-$sig" "$pid" 2>/dev/null
  wait "$pid"
  status=$?
}

# check WHAT: nothing temporary is left, and each output is either as it was or, where the
# signal came after its rename (an export writes the glTF, then the NPZ), the whole new one;
# then the earlier outputs are put back.
check_clean() {
  local left
  left=$(find . -name '.*.tmp.*' | head -n 5)
  [ -z "$left" ] || fail "$1: temporaries left: $left"
  cmp -s existing.mp4 keep.mp4 || [ "$(head -c 8 existing.mp4 | tail -c 4)" = ftyp ] ||
    fail "$1: existing.mp4 is neither the earlier file nor a movie"
  cmp -s existing.glb keep.glb || [ "$(head -c 4 existing.glb)" = glTF ] ||
    fail "$1: existing.glb is neither the earlier file nor a glTF binary"
  [ ! -e frames ] || [ -n "$(find frames -name '*.png' | head -n 1)" ] ||
    fail "$1: an empty frames folder appeared"
  rm -rf frames
  cp keep.mp4 existing.mp4
  cp keep.glb existing.glb
}

landed_int=0
landed_term=0
for ((k = 1; k <= tries; k++)); do
  delay=$($PY -c "import random; random.seed($k); print(round(random.uniform(0.3, 2.0), 3))")
  interrupt INT "$delay" "$FLYER" render R.rec --out existing.mp4 --frames frames --width 320 --height 240
  echo "render, SIGINT after $delay s: exit $status"
  if [ "$status" -eq 130 ]; then
    landed_int=$((landed_int + 1))
    check_clean "render SIGINT $k"
  elif [ "$status" -eq 0 ]; then
    rm -rf frames && cp keep.mp4 existing.mp4 # it finished first: nothing interrupted
  else
    fail "render SIGINT $k: exit $status ($(cat err.txt))"
  fi
done
for ((k = 1; k <= tries; k++)); do
  # The export takes a fraction of a second: the delays shrink until the signal lands.
  delay=$($PY -c "print(round(0.2 / $k, 3))")
  interrupt TERM "$delay" "$FLYER" export R.rec --gltf existing.glb --npz x.npz
  echo "export, SIGTERM after $delay s: exit $status"
  if [ "$status" -eq 143 ]; then
    landed_term=$((landed_term + 1))
    check_clean "export SIGTERM $k"
  elif [ "$status" -eq 0 ]; then
    cp keep.glb existing.glb
  else
    fail "export SIGTERM $k: exit $status ($(cat err.txt))"
  fi
done
# figures hands its charts to tools/figures.py: SIGTERM while it draws ends it too (no
# orphaned Python writing on) and leaves no partial chart. The kills come within the last
# seconds of an uninterrupted run, where the charts are drawn. The flights are at the bare
# step (--substeps 1, half the run's time): what is tested is the interruption.
landed_fig=0
expect_status 0 "$FLYER" evolve --species medium --population 25 --generations 1 --eval-seconds 2 \
  --seed 3 --threads 2 --quiet --out run
start=$(date +%s.%N)
expect_status 0 "$FLYER" figures --runs run --out figref --quiet --substeps 1
took=$($PY -c "print($(date +%s.%N) - $start)")
# our_python: the pids of tools/figures.py processes running in this test's folder.
our_python() {
  for p in $(pgrep -f tools/figures.py); do
    [ "$(readlink "/proc/$p/cwd")" = "$WORK" ] && echo "$p"
  done
  return 0
}
in_python=0
for ((k = 1; k <= (tries + 1) / 2; k++)); do  # half as many: a figures run takes ~6 s
  delay=$($PY -c "import random; random.seed($k); print(round(max(0.5, $took - random.uniform(0.5, 3.5)), 3))")
  set -m
  "$FLYER" figures --runs run --out figs --quiet --substeps 1 >/dev/null 2>err.txt &
  pid=$!
  set +m
  sleep "$delay"
  [ -n "$(our_python)" ] && in_python=$((in_python + 1))
  kill -TERM "$pid" 2>/dev/null
  wait "$pid"
  status=$?
  echo "figures, SIGTERM after $delay of $took s: exit $status"
  sleep 0.2
  [ -z "$(our_python)" ] || fail "figures SIGTERM $k: tools/figures.py outlived flyer"
  if [ "$status" -eq 143 ]; then
    landed_fig=$((landed_fig + 1))
    left=$(find figs -name '.*.tmp*' 2>/dev/null | head -n 3)
    [ -z "$left" ] || fail "figures SIGTERM $k: partial files left: $left"
  elif [ "$status" -ne 0 ]; then
    fail "figures SIGTERM $k: exit $status ($(cat err.txt))"
  fi
  rm -rf figs
  [ "$landed_fig" -ge 1 ] && [ "$in_python" -ge 1 ] && break  # landed where it should
done
[ "$landed_fig" -ge 1 ] || fail "no SIGTERM landed during figures"
[ "$in_python" -ge 1 ] || fail "no SIGTERM came while tools/figures.py drew"
[ "$landed_int" -ge 1 ] || fail "no SIGINT landed during a render"
[ "$landed_term" -ge 1 ] || fail "no SIGTERM landed during an export"
echo "interrupt: $landed_int SIGINTs, $landed_term SIGTERMs and $landed_fig in figures ($in_python while it drew) landed, nothing left behind"

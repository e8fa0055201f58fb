# batch_kill.sh FLYER ROOT [KILLS]: a batch render killed with SIGKILL KILLS times (default
# 3) mid-way and restarted finishes with exactly the files of an uninterrupted one (the same
# names, the same bytes) and no partial MP4 or temporary file left behind.
source "$(cd "$(dirname "$0")/../cli" && pwd)/lib.sh"
kills="${3:-3}"
export LP_NUM_THREADS=1
expect_status 0 "$FLYER" evolve --species medium --grid 5x5 --generations 1 --eval-seconds 1 \
  --seed 5 --threads 2 --quiet --out run
args=(run --top 4 --seconds 1.5 --width 160 --height 120 --threads 2 --quiet)
start=$(date +%s.%N)
expect_status 0 "$FLYER" batch-render "${args[@]}" --out ref
took=$($PY -c "print($(date +%s.%N) - $start)")

landed=0
for ((k = 1; k <= kills; k++)); do
  "$FLYER" batch-render "${args[@]}" --out b >/dev/null 2>err.txt &
  pid=$!
  sleep "$($PY -c "import random; random.seed($k); print(round(random.uniform(0.1, 0.45) * $took, 3))")"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  status=$?
  [ "$status" -eq 137 ] && landed=$((landed + 1))
  echo "kill $k: exit $status, $(ls b 2>/dev/null | grep -c '\.mp4$') MP4s in place"
  # Whatever is in place is whole: each MP4 is the uninterrupted render's, byte for byte.
  for m in b/*.mp4; do
    [ -f "$m" ] || continue
    cmp -s "$m" "ref/$(basename "$m")" || fail "kill $k: $m is in place but not whole"
  done
done
expect_status 0 "$FLYER" batch-render "${args[@]}" --out b
# Only the files of the uninterrupted render: no temporary ones, the same bytes.
(cd ref && find . -type f | sort) >ref.files
(cd b && find . -type f | sort) >b.files
cmp -s ref.files b.files || { diff ref.files b.files; fail "the restarted render left other files"; }
while read -r f; do
  cmp -s "ref/$f" "b/$f" || fail "$f differs from the uninterrupted render"
done <ref.files
# A pass that killed nothing tested nothing.
[ "$landed" -ge 1 ] || fail "no kill landed: every render finished before its kill"
echo "batch_kill: $landed kills landed, $(wc -l <ref.files) files equal to the uninterrupted render"

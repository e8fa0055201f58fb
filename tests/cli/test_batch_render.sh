source "$(dirname "$0")/lib.sh"
export LP_NUM_THREADS=1
expect_status 0 "$FLYER" evolve --species medium --population 25 --generations 2 --eval-seconds 5 \
  --seed 3 --threads 2 --out run
opts=(--runs run --top 3 --seconds 1 --width 160 --height 120)

expect_status 0 "$FLYER" batch-render "${opts[@]}" --threads 2 --out all
contains out.txt "3 creatures (3 rendered, 0 up to date)"
for id in run-M1 run-M2 run-M3; do
  for f in "$id.mp4" "$id.png" "${id}_strip.png" "$id.genome.json" "$id.stamp.json"; do
    [ -s "all/$f" ] || fail "all/$f missing"
  done
done
# The index lists exactly the rendered files, with Table 2 values.
$PY - all <<'PY' || fail "index does not match the files"
import csv, os, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(f"{d}/index.csv")))
assert [r["name"] for r in rows] == ["M1", "M2", "M3"], rows
for r in rows:
    for k in ("movie", "still", "strip"):
        assert os.path.exists(os.path.join(d, r[k])), r[k]
    assert float(r["mass_kg"]) > 0 and float(r["v_mp_m_s"]) > 0
listed = {r[k] for r in rows for k in ("movie", "still", "strip")}
on_disk = {f for f in os.listdir(d) if f.endswith((".mp4", ".png"))}
assert listed == on_disk, (listed ^ on_disk)
md = open(f"{d}/index.md").read()
assert all(r["movie"] in md for r in rows)
PY
# A second run skips what is up to date and touches nothing.
stat -c '%Y %s %n' all/* >before.txt
sleep 1
# (--jobs is the old spelling of --threads, kept for one release.)
expect_status 0 "$FLYER" batch-render "${opts[@]}" --jobs 2 --out all
contains out.txt "(0 rendered, 3 up to date)"
contains err.txt "--jobs is deprecated"
stat -c '%Y %s %n' all/* | grep -v 'index\.' >after.txt
grep -v 'index\.' before.txt | cmp -s - after.txt || fail "an up-to-date output was rewritten"

# --montage: one movie per species with its creatures tiled, at the slowest playback of its
# creatures (auto: each creature's in index.csv); up to date the second time.
expect_status 0 "$FLYER" batch-render "${opts[@]}" --threads 2 --out all --montage
contains out.txt "1 montages rendered"
want=$($PY -c "import csv; print('%.6f' % (1 / min(float(r['playback']) for r in csv.DictReader(open('all/index.csv')))))")
got=$(ffprobe -v error -show_entries format=duration -of csv=p=0 all/medium_montage.mp4)
[ "$got" = "$want" ] || fail "the montage lasts $got s, expected $want (1 s at the slowest playback)"
"$FLYER" info all/medium_montage.mp4 | grep -q "M1, M2, M3" || fail "the montage's tags do not name M1-M3"
expect_status 0 "$FLYER" batch-render "${opts[@]}" --threads 2 --out all --montage
contains out.txt "0 montages rendered"
expect_one_line_error "$FLYER" batch-render "${opts[@]}" --shard 1/2 --montage --out x
rm all/medium_montage.mp4 all/medium_montage.stamp.json

# Two shards make exactly the files of the unsharded run.
expect_status 0 "$FLYER" batch-render "${opts[@]}" --shard 1/2 --out sharded
expect_status 0 "$FLYER" batch-render "${opts[@]}" --shard 2/2 --out sharded
expect_one_line_error "$FLYER" batch-render --merge-index nowhere
expect_status 0 "$FLYER" batch-render --merge-index sharded
[ "$(ls all | sort)" = "$(ls sharded | sort)" ] || fail "file sets differ: $(diff <(ls all) <(ls sharded))"
for f in all/*; do cmp -s "$f" "sharded/$(basename "$f")" || fail "$(basename "$f") differs between sharded and unsharded"; done

# Bad input.
expect_one_line_error "$FLYER" batch-render "${opts[@]}" --shard 3/2 --out x
expect_one_line_error "$FLYER" batch-render "${opts[@]}" --shard 0/0 --out x
expect_one_line_error "$FLYER" batch-render "${opts[@]}" --shard two --out x
expect_one_line_error "$FLYER" batch-render --runs notarun --out x
expect_one_line_error "$FLYER" batch-render "${opts[@]}"
mkdir part && expect_status 0 "$FLYER" batch-render "${opts[@]}" --shard 1/2 --out part
expect_one_line_error "$FLYER" batch-render --merge-index part
contains err.txt "shard 2 of 2"
echo ok

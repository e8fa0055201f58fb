# No output may replace an input (the same file by any path), standard output holds only the
# data asked for, and files of the wrong kind or name are refused with what they are.
source "$(dirname "$0")/lib.sh"
export LP_NUM_THREADS=2
cp "$CREATURES/medium/flapper.json" G.json
expect_status 0 "$FLYER" simulate G.json --seconds 1 --out R.rec
cp R.rec R.png # a recording under a still's name, so the still's input check is what refuses
mkdir sub
ln -s G.json L.json
ln G.json H.json
sums() { md5sum G.json R.rec R.png; }
sums >before.md5

# refused CMD... : exit 2, one line naming the output and the input it would replace.
refused() {
  expect_one_line_error "$@"
  grep -q "is the input" err.txt || fail "no 'is the input' in: $(cat err.txt) ($*)"
  md5sum -c --quiet before.md5 || fail "an input changed: $*"
}
refused "$FLYER" simulate G.json --seconds 1 --out G.json
contains err.txt "--out: G.json: is the input G.json; an output may not replace an input"
refused "$FLYER" simulate G.json --seconds 1 --out sub/../G.json # the same file through ..
refused "$FLYER" simulate G.json --seconds 1 --out L.json        # through a symlink
refused "$FLYER" simulate G.json --seconds 1 --csv H.json        # through a hard link
contains err.txt "--csv: H.json: is the input G.json"
refused "$FLYER" export R.rec --csv R.rec
refused "$FLYER" export R.rec --viewer R.rec
refused "$FLYER" render R.png --still R.png --width 64 --height 64
refused "$FLYER" power-curve G.json --csv G.json
refused "$FLYER" filmstrip R.png --count 1 --out R.png
refused "$FLYER" lineup R.png --out R.png
ln R.rec R.npz # a hard link with an export's extension
refused "$FLYER" export R.rec --npz R.npz
cp R.rec M.mp4 && md5sum M.mp4 >>before.md5 # a recording under a movie's name
refused "$FLYER" montage M.mp4 --out M.mp4 --width 64 --height 64
refused "$FLYER" table G.json --csv G.json
[ -z "$(ls -A | grep '\.tmp\.')" ] || fail "temporary files left: $(ls -A)"

# Standard output holds only the data asked for.
expect_status 0 "$FLYER" simulate G.json --seconds 1 --csv -
head -n 1 out.txt | grep -q '^time_s,' || fail "the CSV on stdout does not start with its header"
[ "$(awk -F, '{print NF}' out.txt | sort -u | wc -l)" = 1 ] || fail "stdout is not only the CSV"
[ "$(wc -l <out.txt)" = 102 ] || fail "stdout: $(wc -l <out.txt) lines, expected 101 rows and a header"
contains err.txt "completed after 1.000 s" # the summary went to stderr
expect_one_line_error "$FLYER" simulate G.json --seconds 1 --csv - --json
contains err.txt "--csv - and --json: both would go to standard output"
expect_one_line_error "$FLYER" power-curve G.json --csv - --json
expect_one_line_error "$FLYER" evolve --species medium --generations 1 --out -
contains err.txt "--out: - (standard output) is not offered for this output; name a file"
[ ! -e ./- ] || fail "evolve --out - made a folder named -"
expect_status 0 "$FLYER" render R.rec --still s.png --width 64 --height 64
grep -q renderer out.txt && fail "the renderer's name is on stdout: $(cat out.txt)"
contains err.txt "renderer: llvmpipe"
[ "$(grep -c renderer err.txt)" = 1 ] || fail "the renderer is named more than once"

# Files of another kind are named as what they are.
expect_one_line_error "$FLYER" simulate R.rec --seconds 1
contains err.txt "R.rec: is a flight recording, not a genome"
expect_one_line_error "$FLYER" info R.rec
contains err.txt "is a flight recording, not a genome"
expect_one_line_error "$FLYER" export G.json --csv t.csv
contains err.txt "G.json: is a JSON file (a genome?), not a flight recording"

# Extensions match what is written, and '-' is standard output or refused.
expect_one_line_error "$FLYER" render R.rec --still x.jpg
contains err.txt "--still: x.jpg: the file is written as png; name it *.png"
expect_one_line_error "$FLYER" filmstrip R.rec --out s.mp4
expect_one_line_error "$FLYER" export R.rec --npz -
contains err.txt "--npz: - (standard output) is not offered for this output"
[ ! -e ./- ] || fail "export --npz - wrote a file named -"
expect_one_line_error "$FLYER" export R.rec --gltf x.gltf

# Bad input exits 2, encoder presets included; numbers read and print as a person writes them.
expect_one_line_error "$FLYER" render R.rec --out m.mp4 --preset foo
contains err.txt '--preset: "foo" is not a libx264 preset (ultrafast, superfast'
[ ! -e m.mp4 ] || fail "a refused render left m.mp4"
expect_one_line_error "$FLYER" simulate G.json --seconds 0x10
contains err.txt '--seconds: "0x10" is not a number'
expect_one_line_error "$FLYER" simulate G.json --seconds 0.001
contains err.txt "--seconds: 0.001 s is shorter than one step of medium, 0.01 s"
expect_one_line_error "$FLYER" simulate G.json --seconds -1
contains err.txt "--seconds: -1 is out of range [1e-9, 100000]"
expect_one_line_error "$FLYER" simulate G.json --second 3
contains err.txt "--second: unknown option; did you mean --seconds?"
expect_one_line_error "$FLYER" render R.rec --stil s.png
contains err.txt "--stil: unknown option; did you mean --still?"

# A non-viable flight reports no end altitude: its last state is not physics.
expect_status 0 "$FLYER" simulate "$GENOMES/tumbling_heavy.json" --seconds 5 --substeps 1
contains out.txt "nonviable after"
contains out.txt "at launch (lowest"
grep -q -- "-> 0.000 m" out.txt && fail "a non-viable flight reports an end altitude of 0"
echo ok

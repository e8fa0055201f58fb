source "$(dirname "$0")/lib.sh"
base=(--population 25 --generations 1 --eval-seconds 1)

expect_one_line_error "$FLYER" evolve --species dragon "${base[@]}" --out a
contains err.txt 'unknown species "dragon"'
expect_one_line_error "$FLYER" evolve --species medium --grid 7x7 --population 50 --generations 1 --out a
contains err.txt "does not fit the grid"
expect_one_line_error "$FLYER" evolve --species medium --grid 3x3 --generations 1 --out a
expect_one_line_error "$FLYER" evolve --species medium --grid axb --generations 1 --out a
expect_one_line_error "$FLYER" evolve --species medium --population 0 --generations 1 --out a
expect_one_line_error "$FLYER" evolve --species medium --population 29 --generations 1 --out a
expect_one_line_error "$FLYER" evolve --species medium "${base[@]/--generations/--generations}" --generations 0 --out a
expect_one_line_error "$FLYER" evolve --species medium --population 25 --generations -3 --out a
expect_one_line_error "$FLYER" evolve --species medium "${base[@]}" --threads 0 --out a
expect_one_line_error "$FLYER" evolve --species medium "${base[@]}" --eval-seconds -1 --out a
expect_one_line_error "$FLYER" evolve --species medium "${base[@]}"
expect_one_line_error "$FLYER" evolve --species medium "${base[@]}" --out /proc/flyer-cannot-write
[ -e a ] && fail "a failed start left a directory"

# A non-empty directory is not taken over, and what is in it stays.
mkdir full && echo precious >full/notes.txt
expect_one_line_error "$FLYER" evolve --species medium "${base[@]}" --out full
contains err.txt "not empty"
[ "$(cat full/notes.txt)" = precious ] || fail "notes.txt changed"

# Corrupt and foreign checkpoints are refused and left as they are.
expect_status 0 "$FLYER" evolve --species medium "${base[@]}" --threads 1 --out run
cp run/checkpoint.json good.json
head -c 5000 good.json >run/checkpoint.json
cp run/checkpoint.json corrupt.json
expect_one_line_error "$FLYER" evolve --resume run
contains err.txt "checkpoint.json"
cmp -s run/checkpoint.json corrupt.json || fail "a corrupt checkpoint was changed"
cp "$GENOMES/valid.json" run/checkpoint.json
expect_one_line_error "$FLYER" evolve --resume run
contains err.txt 'field format'
cmp -s run/checkpoint.json "$GENOMES/valid.json" || fail "a foreign checkpoint was changed"
cp good.json run/checkpoint.json
expect_one_line_error "$FLYER" evolve --resume run --species small
expect_one_line_error "$FLYER" evolve --resume run --generations 0
expect_one_line_error "$FLYER" evolve --resume nowhere
# --launch-bank: kept in the run's config, in range, fixed for the run.
expect_one_line_error "$FLYER" evolve --species medium "${base[@]}" --launch-bank 91 --out b
expect_status 0 "$FLYER" evolve --species medium "${base[@]}" --threads 1 --launch-bank 2 --out banked
[ "$(json_get banked/config.json "j['run']['eval']['launch_bank_deg']")" = 2.0 ] ||
  fail "config.json does not keep --launch-bank: $(cat banked/config.json)"
# evolve banks every evaluation 5 degrees unless told otherwise; a level run's config names no
# bank, as every run's before the default, which resume level.
[ "$(json_get run/config.json "j['run']['eval']['launch_bank_deg']")" = 5.0 ] ||
  fail "a run without --launch-bank is not banked 5 degrees: $(cat run/config.json)"
expect_status 0 "$FLYER" evolve --species medium "${base[@]}" --threads 1 --launch-bank 0 --out level
grep -q launch_bank level/config.json && fail "a level run's config names a bank"
expect_one_line_error "$FLYER" evolve --resume banked --launch-bank 0
# --launch: eq. (14) by default, which names no launch; fixed (the species' 10 m) is kept in
# the config and in every genome file the run writes, so that a standalone flight starts where
# the run started it.
grep -q '"launch"' run/config.json run/best/gen_0001.json && fail "a default run names a launch"
expect_status 0 "$FLYER" evolve --species medium "${base[@]}" --threads 1 --launch fixed --out fixed
[ "$(json_get fixed/config.json "j['run']['eval']['launch']")" = fixed ] ||
  fail "a --launch fixed run's config does not say so: $(cat fixed/config.json)"
[ "$(json_get fixed/best/gen_0001.json "j['launch']")" = fixed ] ||
  fail "a fixed run's best genome does not say so: $(head -c 300 fixed/best/gen_0001.json)"
expect_one_line_error "$FLYER" evolve --species medium "${base[@]}" --launch high --out c
start='j[0]["cruise"]["flights"][0]["altitude_start_m"]'
expect_status 0 "$FLYER" qualify fixed/best/gen_0001.json --seconds 0.1 --cruise-seconds 0.1 --json
$PY -c "import sys; sys.exit(abs($(json_get out.txt "$start") - 10) > 0.05)" ||
  fail "qualify does not fly a fixed creature from 10 m: $(json_get out.txt "$start")"
# --launch eq14 flies it from eq. (14)'s height instead.
expect_status 0 "$FLYER" qualify fixed/best/gen_0001.json --seconds 0.1 --cruise-seconds 0.1 \
  --launch eq14 --json
eq14_start=$(json_get out.txt "$start")
expect_status 0 "$FLYER" info fixed/best/gen_0001.json --json
loading=$(json_get out.txt 'j["wing_loading_g_cm2"]')
$PY -c "import sys; sys.exit(abs($eq14_start - 2 * 10 / 1.3 * $loading) > 0.05)" ||
  fail "qualify --launch eq14 flies from $eq14_start m, eq. (14) gives $loading g/cm2"
echo ok

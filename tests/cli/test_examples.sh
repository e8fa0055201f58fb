source "$(dirname "$0")/lib.sh"
# The examples of the command reference (apps/flyer/examples.cpp, in every --help and in
# docs/COMMANDS.md) run as written from a folder that holds the repository's assets: those of
# the commands that take seconds, in the reference's order (export reads what simulate wrote).
# The run-wide ones (evolve, best, skeletons, table, figures, report, batch-render, montage), render --out
# and disturb (a 720p movie for each roll) take minutes or tens of seconds at their settings:
# cli.test_help checks that they name only real options.
ln -s "$ROOT/assets" assets
for cmd in validate info simulate converge export power-curve coefficients render filmstrip lineup \
  strouhal; do
  "$FLYER" help --markdown | awk -v c="$cmd" '
    /^## flyer / {here = ($3 == c)}
    here && /^```sh$/ {inside = 1; next}
    here && /^```$/ {inside = 0}
    here && inside && /^flyer / {print}' >lines.txt
  [ -s lines.txt ] || fail "$cmd has no example"
  while IFS= read -r line; do
    case "$line" in *" --out m1.mp4"*) continue ;; esac  # a 20 s 720p movie: minutes
    read -r -a words <<<"${line#flyer }"
    expect_status 0 "$FLYER" "${words[@]}"
    echo "ran: $line"
  done <lines.txt
done
for f in m1.rec m1.csv m1.glb m1.npz m1_power.csv cl_cd.csv m1.png m1_strip.png lineup.png; do
  [ -s "$f" ] || fail "the examples did not write $f"
done
echo "examples: ok"

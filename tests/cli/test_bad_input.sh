source "$(dirname "$0")/lib.sh"

# No command, an unknown command, and every command without its arguments: exit 2, a message,
# never a signal.
expect_status 2 "$FLYER"
expect_status 2 "$FLYER" fly
contains err.txt 'unknown command "fly"'
expect_status 0 "$FLYER" --help
for cmd in validate info simulate export power-curve coefficients; do
  expect_user_error "$FLYER" "$cmd"
  expect_status 0 "$FLYER" "$cmd" --help
  contains out.txt "flyer $cmd"
done

# Garbage in place of a genome, for every command that reads one.
head -c 3000 /dev/urandom >garbage.json
for cmd in validate info simulate power-curve; do
  run "$FLYER" "$cmd" garbage.json
  [ "$status" -eq 2 ] || fail "$cmd on garbage exited $status"
done
echo ok

source "$(dirname "$0")/lib.sh"

expect_status 0 "$FLYER" validate "$GENOMES/valid.json"
contains out.txt "valid.json: ok"

# Every malformed fixture: exit 2, the file and the expected field named.
n=0
while IFS=$'\t' read -r file expected; do
  case "$file" in \#*|"") continue ;; esac
  expect_status 2 "$FLYER" validate "$GENOMES/bad/$file"
  contains err.txt "$GENOMES/bad/$file"
  contains err.txt "$expected"
  n=$((n + 1))
done <"$GENOMES/bad/EXPECTED.tsv"
[ "$n" -ge 15 ] || fail "only $n fixtures"

# Several files: one line per problem, status 2 if any is bad.
expect_status 2 "$FLYER" validate "$GENOMES/valid.json" "$GENOMES/bad/psi_out_of_range.json" \
  "$GENOMES/bad/body_too_long.json"
[ "$(wc -l <err.txt)" -eq 2 ] || fail "expected two problem lines: $(cat err.txt)"
contains out.txt "valid.json: ok"

# Missing, empty and directory arguments.
expect_status 2 "$FLYER" validate does-not-exist.json
contains err.txt "does-not-exist.json"
: >empty.json
expect_status 2 "$FLYER" validate empty.json
contains err.txt "empty.json: empty file"
expect_user_error "$FLYER" validate

# Shipped creatures are all valid.
expect_status 0 "$FLYER" validate "$CREATURES"/*/*.json
echo ok

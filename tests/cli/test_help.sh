# Every command's help agrees with its option table (tests/cli/help_check.py): the synopsis
# names only real options and shows an option as required exactly when it is, each default is
# printed once, and each example names only options of its command. Help texts are wrapped,
# `flyer --help CMD` is CMD's help, an unknown command is one line, and docs/COMMANDS.md and
# docs/man/ are what `flyer help --markdown` and `flyer help --man CMD` write.
source "$(dirname "$0")/lib.sh"
expect_status 0 "$FLYER" --help
cmds=$(sed -n '/^commands:/,/^$/p' out.txt | awk 'NR > 1 && NF {print $1}')
[ "$(echo "$cmds" | wc -w)" -ge 20 ] || fail "flyer --help lists only: $cmds"
: >list.txt
for c in $cmds; do
  expect_status 0 "$FLYER" "$c" --help
  cp out.txt "help_$c.txt"
  printf '%s\t%s\n' "$c" "$PWD/help_$c.txt" >>list.txt
  long=$(awk '/^Usage:/ {exit} length > 80' "help_$c.txt" | head -n 1)
  [ -z "$long" ] || fail "$c --help: its description is not wrapped at 80 columns: $long"
  expect_status 0 "$FLYER" --help "$c"
  cmp -s out.txt "help_$c.txt" || fail "flyer --help $c is not flyer $c --help"
done
$PY "$ROOT/tests/cli/help_check.py" <list.txt || fail "the help texts disagree with the tables"

# The committed command reference is what the program writes from the same tables.
expect_status 0 "$FLYER" help --markdown
cmp -s out.txt "$ROOT/docs/COMMANDS.md" || {
  diff "$ROOT/docs/COMMANDS.md" out.txt | head -n 20
  fail "docs/COMMANDS.md differs from flyer help --markdown: regenerate it (flyer help --markdown > docs/COMMANDS.md)"
}
for c in $cmds; do grep -q "^## flyer $c\$" out.txt || fail "the reference has no section for $c"; done
# And each command's manual page (tools/man_pages.sh), which man renders without a warning.
for c in $cmds; do
  expect_status 0 "$FLYER" help --man "$c"
  cmp -s out.txt "$ROOT/docs/man/flyer-$c.1" ||
    fail "docs/man/flyer-$c.1 differs from flyer help --man $c: regenerate (tools/man_pages.sh FLYER)"
  for section in NAME SYNOPSIS DESCRIPTION "EXIT STATUS"; do
    grep -q "^.SH $section\$" out.txt || fail "flyer help --man $c has no $section"
  done
  if command -v groff >/dev/null; then
    warnings=$(groff -man -Tutf8 -ww -z out.txt 2>&1)
    [ -z "$warnings" ] || fail "flyer help --man $c: groff warns: $warnings"
  fi
done
[ "$(ls "$ROOT/docs/man" | wc -l)" -eq "$(echo "$cmds" | wc -w)" ] || fail "docs/man/ holds pages of no command"
expect_one_line_error "$FLYER" help --man simulat

expect_one_line_error "$FLYER" simulat
contains err.txt 'unknown command "simulat"; did you mean simulate?'
echo ok

# Every command's help agrees with its option table (tests/cli/help_check.py): the synopsis
# names only real options and shows an option as required exactly when it is, each default is
# printed once, and each example names only options of its command. Help texts are wrapped,
# `flyer --help CMD` is CMD's help, an unknown command is one line, and docs/COMMANDS.md is
# what `flyer help --markdown` writes.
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

expect_one_line_error "$FLYER" simulat
contains err.txt 'unknown command "simulat"; did you mean simulate?'
echo ok

#!/usr/bin/env bash
# tools/man_pages.sh FLYER: writes docs/man/flyer-COMMAND.1 for every command from the option
# tables (flyer help --man COMMAND), which cli.test_help compares with the program's; read one
# with `man -l docs/man/flyer-render.1`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
flyer="$1"
mkdir -p "$root/docs/man"
for c in $("$flyer" --help | sed -n '/^commands:/,/^$/p' | awk 'NR > 1 && NF {print $1}'); do
  "$flyer" help --man "$c" >"$root/docs/man/flyer-$c.1"
done
echo "tools/man_pages.sh: wrote $(ls "$root/docs/man" | wc -l) pages in docs/man/"

# Every example of the docs that shows output is run and compared (tools/doc_examples.py, as
# Python's doctest): a changed creature, number or message fails here until the docs are
# regenerated with tools/doc_examples.py --update README.md docs/*.md.
source "$(dirname "$0")/lib.sh"
$PY "$ROOT/tools/doc_examples.py" --flyer "$FLYER" "$ROOT/README.md" "$ROOT"/docs/*.md ||
  fail "the docs' examples print something else now (tools/doc_examples.py --update regenerates them)"

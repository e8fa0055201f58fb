# Helpers for the end-to-end tests of the flyer program. Each test script is run by CTest as
#   bash test_X.sh FLYER_BINARY PROJECT_ROOT
# and fails (exit 1) at the first broken expectation, printing what it saw.
set -u
FLYER="$1"
ROOT="$2"
export FLYER_ASSETS="$ROOT/assets"
WORK="$(mktemp -d "${TMPDIR:-/tmp}/flyer_cli.XXXXXX")"
trap 'rm -rf "$WORK"' EXIT
cd "$WORK" || exit 1
CREATURES="$ROOT/assets/creatures"
GENOMES="$ROOT/tests/data/genomes"
PY=python3

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# run CMD...: runs it, keeping its status in $status, stdout in out.txt, stderr in err.txt.
run() {
  "$@" >out.txt 2>err.txt
  status=$?
}

# expect_status N CMD...
expect_status() {
  local want="$1"
  shift
  run "$@"
  if [ "$status" != "$want" ]; then
    echo "--- stdout"; cat out.txt; echo "--- stderr"; cat err.txt
    fail "expected exit $want, got $status: $*"
  fi
}

# expect_user_error CMD...: exit 2, at least one line on stderr, starting with "flyer", no crash.
expect_user_error() {
  expect_status 2 "$@"
  local lines
  lines=$(wc -l <err.txt)
  [ "$lines" -ge 1 ] || fail "no message on stderr: $*"
  grep -q "^flyer" err.txt || fail "message does not start with flyer: $(cat err.txt)"
}

# expect_one_line_error CMD...: as expect_user_error, and the message is one line.
expect_one_line_error() {
  expect_user_error "$@"
  [ "$(wc -l <err.txt)" -eq 1 ] || fail "expected one line on stderr, got: $(cat err.txt)"
}

# contains FILE TEXT
contains() {
  grep -qF -- "$2" "$1" || { echo "--- $1"; cat "$1"; fail "$1 does not contain: $2"; }
}

# json_get FILE EXPR: prints a value of the JSON document in FILE (EXPR in Python, on j).
json_get() {
  $PY -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"
}

# check PYTHON_EXPR MESSAGE: fails unless the expression is true.
check() {
  $PY -c "import sys; sys.exit(0 if ($1) else 1)" || fail "$2"
}

# digest RUN_DIR: the parts of a run that an interrupted and resumed run must reproduce, in
# RUN_DIR.stats (stats.csv without wall_s, column 14) and RUN_DIR.state (the population and
# the hall of fame).
digest() {
  cut -d, -f1-13,15- "$1/stats.csv" >"$1.stats"
  $PY - "$1" <<'PY' >"$1.state"
import json, sys
cp = json.load(open(sys.argv[1] + "/checkpoint.json"))
print(json.dumps(cp["population"], sort_keys=True))
print(json.dumps(json.load(open(sys.argv[1] + "/hall_of_fame.json")), sort_keys=True))
PY
}

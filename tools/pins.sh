#!/usr/bin/env bash
# tools/pins.sh FLYER [--update]: the fingerprints that pin flyer's results, one "NAME SHA256"
# line each, compared by cli.test_pins with tests/data/pins.txt:
#   resume/converged-short-medium  the kept run docs/results/converged-short/medium (explicit
#                                  step) resumed for 1 generation: stats (without wall_s),
#                                  population and hall of fame
#   run/medium-5x5-seed5           a new seeded run at the default step, 2 generations
#   flight/SPECIES/NAME            each shipped creature's first 2 s, as trajectory CSV
# A change that moves them fails the test until --update rewrites tests/data/pins.txt in the
# same commit, whose message says why they moved.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
flyer="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
export FLYER_ASSETS="$root/assets"
work="$(mktemp -d "${TMPDIR:-/tmp}/flyer_pins.XXXXXX")"
trap 'rm -rf "$work"' EXIT
sha() { sha256sum | cut -d' ' -f1; }
# run_digest DIR: what a run must reproduce, whatever the machine's speed.
run_digest() {
  {
    cut -d, -f1-13,15- "$1/stats.csv"
    python3 -c "import json,sys; c=json.load(open(sys.argv[1])); print(json.dumps([c['population'], c['generation'], c['next_id'], c['random_state']], sort_keys=True))" "$1/checkpoint.json"
    python3 -c "import json,sys; print(json.dumps(json.load(open(sys.argv[1])), sort_keys=True))" "$1/hall_of_fame.json"
  } | sha
}
pins() {
  cp -r "$root/docs/results/converged-short/medium" "$work/kept"
  "$flyer" evolve --resume "$work/kept" --generations 61 --threads 2 --quiet >/dev/null
  echo "resume/converged-short-medium $(run_digest "$work/kept")"
  "$flyer" evolve --species medium --grid 5x5 --generations 2 --eval-seconds 2 --seed 5 \
    --threads 2 --quiet --out "$work/new" >/dev/null
  echo "run/medium-5x5-seed5 $(run_digest "$work/new")"
  for g in "$root"/assets/creatures/*/*.json; do
    name="$(basename "$(dirname "$g")")/$(basename "$g" .json)"
    echo "flight/$name $("$flyer" simulate "$g" --seconds 2 --csv - 2>/dev/null | sha)"
  done
}
if [ "${2:-}" = "--update" ]; then
  pins >"$root/tests/data/pins.txt"
  echo "tools/pins.sh: wrote tests/data/pins.txt ($(wc -l <"$root/tests/data/pins.txt") pins)"
else
  pins
fi

# A run with a species file (--species path/to/x.json): its genomes name the file, so best,
# info and simulate read them afterwards from anywhere (issue 13: they said "unknown species").
source "$(dirname "$0")/lib.sh"
mkdir -p my/species
$PY - "$ROOT/assets/species/medium.json" my/species/gull.json <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["name"] = "gull"
json.dump(s, open(sys.argv[2], "w"), indent=2)
PY
expect_status 0 "$FLYER" evolve --species my/species/gull.json --grid 5x5 --generations 1 \
  --eval-seconds 0.5 --seed 3 --threads 1 --out run
expect_status 0 "$FLYER" best run --top 1 --out picked --prefix g
genome="$(ls picked/*.json | head -n 1)"
[ -n "$genome" ] || fail "best wrote no genome"
want="$(cd my/species && pwd)/gull.json"
[ "$(json_get "$genome" "j['species']")" = "$want" ] || fail "species field: $(json_get "$genome" "j['species']"), expected $want"
mkdir elsewhere && cd elsewhere || fail "cd"
expect_status 0 "$FLYER" info "../$genome"
contains out.txt "(gull)"
expect_status 0 "$FLYER" info ../run/best/gen_0001.json
expect_status 0 "$FLYER" simulate "../$genome" --seconds 0.2 --out g.rec
# Resumed, the run still knows its species file.
cd .. || fail "cd"
expect_status 0 "$FLYER" evolve --resume run --generations 2 --threads 1
[ "$(json_get run/best/gen_0002.json "j['species']")" = "$want" ] || fail "resumed run lost the species file"
# A moved species file is named in the error, not taken for an unknown species name.
mv my/species/gull.json my/species/gone.json
expect_one_line_error "$FLYER" info "$genome"
contains err.txt "gull.json"
echo ok

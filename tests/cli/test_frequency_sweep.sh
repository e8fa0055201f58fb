# tools/frequency_sweep.py: a genome flown with only its cycle period changed, across its
# species' frequency range, each flight checked by flyer converge, with --torque-mgb through a
# copy of the species file.
source "$(dirname "$0")/lib.sh"
SWEEP="$ROOT/tools/frequency_sweep.py"
M1="$GENOMES/level_bred_M1.json"  # the M1 of the level-launched runs
expect_status 0 /usr/bin/python3 "$SWEEP" "$M1" --points 2 --seconds 2 --flyer "$FLYER" --csv a.csv
expect_status 0 /usr/bin/python3 "$SWEEP" "$M1" --points 2 --seconds 2 --flyer "$FLYER" \
  --torque-mgb 0.5 --csv b.csv
$PY - "$M1" <<'PY' || fail "frequency sweep: $(cat a.csv b.csv)"
import csv, json, sys
own = 1 / json.load(open(sys.argv[1]))["cycle_period"]
a = list(csv.DictReader(open("a.csv")))
b = list(csv.DictReader(open("b.csv")))
# The medium range's ends (1 and 8 Hz) and the creature's own frequency, in order.
assert [float(r["frequency_hz"]) for r in a] == [1.0, round(own, 6), 8.0], a
assert [r["own"] for r in a] == ["False", "True", "False"], a
for r in a + b:
    assert r["converged"] in ("True", "False") and r["end"] == "completed", r
    assert all(0 < float(r[t]) <= 1 for t in ("speed_term", "equilibrium_term", "moment_term",
                                              "torque_term")), r
# A faster beat costs more torque (eq. 13's fourth term falls).
assert float(a[0]["torque_term"]) > float(a[1]["torque_term"]) > float(a[2]["torque_term"]), a
# A tenth of the torque limit binds: the same creature flies otherwise.
assert a[1]["altitude_end_m"] != b[1]["altitude_end_m"], (a[1], b[1])
PY
# --frequencies: those, with the own one, in order; one outside the range or not a number is
# refused without a CSV.
expect_status 0 /usr/bin/python3 "$SWEEP" "$M1" --frequencies 3,2 --seconds 2 --flyer "$FLYER" \
  --csv d.csv
$PY - "$M1" <<'PY' || fail "frequency sweep --frequencies: $(cat d.csv)"
import csv, json, sys
own = 1 / json.load(open(sys.argv[1]))["cycle_period"]
d = list(csv.DictReader(open("d.csv")))
assert [float(r["frequency_hz"]) for r in d] == [2.0, round(own, 6), 3.0], d
assert [r["own"] for r in d] == ["False", "True", "False"], d
PY
expect_status 2 /usr/bin/python3 "$SWEEP" "$M1" --frequencies 2,9 --flyer "$FLYER" --csv e.csv
grep -q "9 Hz is outside the species' range, 1-8 Hz" err.txt || fail "range not named: $(cat err.txt)"
expect_status 2 /usr/bin/python3 "$SWEEP" "$M1" --frequencies 2,fast --flyer "$FLYER" --csv e.csv
grep -q "not a list of numbers" err.txt || fail "bad list not named: $(cat err.txt)"
[ -e e.csv ] && fail "a refused sweep wrote its CSV"
# The own-frequency row is the creature's own flight, to the bit.
expect_status 0 "$FLYER" converge "$M1" --seconds 2 --json
$PY - <<'PY' || fail "own row against flyer converge: $(cat out.txt)"
import csv, json
[c] = json.load(open("out.txt"))
own = [r for r in csv.DictReader(open("a.csv")) if r["own"] == "True"][0]
assert float(own["fitness"]) == c["flights"][0]["fitness"], (own, c["flights"][0])
assert float(own["altitude_end_m"]) == c["flights"][0]["altitude_end_m"], own
PY
expect_status 2 /usr/bin/python3 "$SWEEP" "$M1" --points 1 --flyer "$FLYER" --csv c.csv
expect_status 2 /usr/bin/python3 "$SWEEP" missing.json --flyer "$FLYER" --csv c.csv
grep -q "missing.json" err.txt || fail "no file named: $(cat err.txt)"
[ -e c.csv ] && fail "a refused sweep wrote its CSV"
echo "frequency sweep: ok"

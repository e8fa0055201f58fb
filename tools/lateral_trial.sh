#!/usr/bin/env bash
# The robustness issue's trial: the article-size medium population (20x20, 45 s evaluations)
# bred with a level launch (lateral-bank0) and with its evaluation launched banked 5 degrees
# (lateral-bank5), 60 generations each, one thread each, for seeds 11 (lateral-bankB) and 12
# (lateral-bankB-s12):
#   tools/lateral_trial.sh resume   restore each run from docs/results/trials/ when runs/ lacks
#                                   it, then run both to 60 generations, niced (nohup ... &)
#   tools/lateral_trial.sh save     keep each run's config, stats, hall of fame and latest
#                                   checkpoint (xz) in docs/results/trials/RUN/
#   tools/lateral_trial.sh evaluate each finished run's best against a banked long flight,
#                                   a 10 deg banked launch and the 100 N m roll (a table)
# Its bests are then tested on what they were not bred on: flyer qualify --banked-cruise 2,
# flyer disturb --roll.
set -euo pipefail
cd "$(dirname "$0")/.."
FLYER="${FLYER:-build/apps/flyer/flyer}"
export FLYER_ASSETS="$PWD/assets"
GENERATIONS=60
RUNS="0:11 5:11 0:12 5:12"  # bank:seed
run_name() { if [ "$2" = 11 ]; then echo "lateral-bank$1"; else echo "lateral-bank$1-s$2"; fi; }
case "${1:-}" in
  resume)
    mkdir -p runs
    for run_seed in $RUNS; do
      bank=${run_seed%:*} seed=${run_seed#*:}
      run=$(run_name "$bank" "$seed") kept="docs/results/trials/$(run_name "$bank" "$seed")"
      done=0
      for stats in "runs/$run/stats.csv" "$kept/stats.csv"; do
        [ -f "$stats" ] && [ "$(tail -n 1 "$stats" | cut -d, -f1)" = "$GENERATIONS" ] && done=1
      done
      [ "$done" = 1 ] && continue  # finished here or kept finished
      if [ ! -f "runs/$run/checkpoint.json" ] && [ -f "$kept/checkpoint.json.xz" ]; then
        mkdir -p "runs/$run"
        cp "$kept/config.json" "$kept/stats.csv" "runs/$run/"
        xz -dc "$kept/hall_of_fame.json.xz" >"runs/$run/hall_of_fame.json"
        xz -dc "$kept/checkpoint.json.xz" >"runs/$run/checkpoint.json"
      fi
      if [ -f "runs/$run/checkpoint.json" ]; then
        nice -n 19 "$FLYER" evolve --resume "runs/$run" --generations $GENERATIONS --threads 1 \
          --quiet 2>>"runs/$run.log" &
      else
        nice -n 19 "$FLYER" evolve --species medium --generations $GENERATIONS --seed "$seed" \
          --launch-bank "$bank" --threads 1 --quiet --out "runs/$run" 2>>"runs/$run.log" &
      fi
    done
    wait
    ;;
  save)
    for run_seed in $RUNS; do
      bank=${run_seed%:*} seed=${run_seed#*:}
      run=$(run_name "$bank" "$seed") kept="docs/results/trials/$(run_name "$bank" "$seed")"
      [ -f "runs/$run/checkpoint.json" ] || continue
      mkdir -p "$kept"
      cp "runs/$run/config.json" "runs/$run/stats.csv" "$kept/"
      xz -9c "runs/$run/checkpoint.json" >"$kept/checkpoint.json.xz"
      xz -9c "runs/$run/hall_of_fame.json" >"$kept/hall_of_fame.json.xz"
      echo "lateral_trial: saved $run at generation $(tail -n 1 "$kept/stats.csv" | cut -d, -f1)"
    done
    ;;
  evaluate)
    # Each finished run's best against what it was not bred on, one Markdown row a run: the
    # shipping rule with a 2 deg banked long flight (strict), 120 s launched banked 10 deg, and
    # the article's 100 N m roll for one step with 60 s recorded after it.
    work="$(mktemp -d)"
    trap 'rm -rf "$work"' EXIT
    echo "| run | best (id, fitness) | qualify --banked-cruise 2 | 120 s banked 10 deg | 100 N m roll, 60 s after |"
    echo "|---|---|---|---|---|"
    for run_seed in $RUNS; do
      bank=${run_seed%:*} seed=${run_seed#*:}
      run=$(run_name "$bank" "$seed")
      [ -f "runs/$run/stats.csv" ] &&
        [ "$(tail -n 1 "runs/$run/stats.csv" | cut -d, -f1)" = "$GENERATIONS" ] || continue
      # The fittest of the population and the hall of fame (its row: name id born fitness ...).
      fitness=$("$FLYER" best "runs/$run" --top 1 --out "$work/$run" --prefix B |
        awk '$1 == "B1" {print "id " $2 ", " $4}')
      g="$work/$run/B1.json"
      q=$({ "$FLYER" qualify "$g" --banked-cruise 2 --threads 1 || true; } | head -n 1 |
        sed 's/^B1 ([a-z]*): //')  # exit 3: does not qualify
      b=$("$FLYER" simulate "$g" --seconds 120 --launch-bank 10 --json 2>/dev/null |
        python3 -c "import json,sys; j=json.load(sys.stdin); print(j['end_reason'], round(j['flight_time_s'], 1), 's')")
      "$FLYER" disturb "$g" --roll --torque 100 --after-steps 6000 --no-render --quiet \
        --out "$work/$run-roll" >/dev/null
      r=$(python3 -c "import json,sys; m=json.load(open(sys.argv[1]))[0]; print(m['path'], 'after', m['flown_after_impulse_s'], 's, lost', round(m['altitude_lost_m'], 1), 'm')" \
        "$work/$run-roll/metrics.json")
      echo "| $run (bank $bank, seed $seed) | $fitness | $q | $b | $r |"
    done
    ;;
  *) echo "usage: tools/lateral_trial.sh resume|save|evaluate" >&2; exit 2 ;;
esac

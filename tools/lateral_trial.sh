#!/usr/bin/env bash
# The robustness issue's trial: the article-size medium population (20x20, 45 s evaluations)
# bred with a level launch (lateral-bank0) and with its evaluation launched banked 5 degrees
# (lateral-bank5), 60 generations each, one thread each, for seeds 11 (lateral-bankB) and 12
# (lateral-bankB-s12):
#   tools/lateral_trial.sh resume   restore each run from docs/results/trials/ when runs/ lacks
#                                   it, then run both to 60 generations, niced (nohup ... &)
#   tools/lateral_trial.sh save     keep each run's config, stats, hall of fame and latest
#                                   checkpoint (xz) in docs/results/trials/RUN/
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
  *) echo "usage: tools/lateral_trial.sh resume|save" >&2; exit 2 ;;
esac

#!/usr/bin/env bash
# The loading question (the robustness issue, item 2): short medium runs over three factors,
# two seeds each, to see what sets the evolved creatures' wing loading:
#   launch       eq14 (eq. (14): heavier loading starts higher) or fixed (the species' height)
#   fitness mean evaluation (over all T_eval steps, the default) or flown (the flown steps)
#   launch bank  0 (level) or 5 degrees
# Each run: 100 creatures (10x10), 120 generations, T_eval 30 s (and four at 45 s), one thread,
# niced (NICE, default 19).
#   tools/loading_factorial.sh resume    start or resume every run in runs/loading/, two at a time
#   tools/loading_factorial.sh save      keep each run's config, stats and latest checkpoint (xz)
#                                        in docs/results/loading/RUN/
#   tools/loading_factorial.sh report    per finished run, the best three's wing loading, mass and
#                                        frequency (flyer best, flyer info), as Markdown
#   tools/loading_factorial.sh lateral   per finished run, its best flown 120 s level, banked 2 and
#                                        10 degrees, and after the article's 100 N m roll
#                                        (tools/robustness.py), as Markdown
set -euo pipefail
cd "$(dirname "$0")/.."
FLYER="${FLYER:-build/apps/flyer/flyer}"
export FLYER_ASSETS="$PWD/assets"
GENERATIONS=120
runs() {
  for launch in eq14 fixed; do
    for mean in evaluation flown; do
      for bank in 0 5; do
        for seed in 1 2; do echo "$launch $mean $bank $seed 30"; done
      done
    done
  done
  # T_eval 45 s, the article's, in the default cell under both launches: whether the longer
  # evaluation is what raises the loading at the article's setting with the launch fixed.
  for launch in fixed eq14; do
    for seed in 1 2; do echo "$launch evaluation 5 $seed 45"; done
  done
}
name() { echo "$1-$2-bank$3-s$4$([ "$5" = 30 ] || echo "-t$5")"; }
# A Markdown table's head, with a scratch folder ($work) for its rows.
table_head() {
  work="$(mktemp -d)"
  trap 'rm -rf "$work"' EXIT
  echo "$1"
  echo "$1" | sed 's/ [^|]* |/---|/g'
}
finished() { [ -f "$1/stats.csv" ] && [ "$(tail -n 1 "$1/stats.csv" | cut -d, -f1)" = "$GENERATIONS" ]; }
case "${1:-}" in
  resume)
    mkdir -p runs/loading
    runs | while read -r launch mean bank seed teval; do
      run="runs/loading/$(name "$launch" "$mean" "$bank" "$seed" "$teval")"
      kept="docs/results/loading/$(basename "$run")"
      finished "$run" && continue
      if [ ! -f "$run/checkpoint.json" ] && [ -f "$kept/checkpoint.json.xz" ]; then
        mkdir -p "$run"
        cp "$kept/config.json" "$kept/stats.csv" "$run/"
        xz -dc "$kept/checkpoint.json.xz" >"$run/checkpoint.json"
      fi
      if [ -f "$run/checkpoint.json" ]; then
        cmd=("$FLYER" evolve --resume "$run" --generations $GENERATIONS --threads 1 --quiet)
      else
        rm -rf "$run"
        cmd=("$FLYER" evolve --species medium --grid 10x10 --generations $GENERATIONS
          --eval-seconds "$teval" --seed "$seed" --launch "$launch" --fitness-mean "$mean"
          --launch-bank "$bank" --threads 1 --quiet --out "$run")
      fi
      nice -n "${NICE:-19}" "${cmd[@]}" 2>>"$run.log" &
      # Two at a time: one a core.
      while [ "$(jobs -rp | wc -l)" -ge 2 ]; do sleep 5; done
    done
    wait
    ;;
  save)
    runs | while read -r launch mean bank seed teval; do
      run="runs/loading/$(name "$launch" "$mean" "$bank" "$seed" "$teval")"
      kept="docs/results/loading/$(basename "$run")"
      [ -f "$run/checkpoint.json" ] || continue
      mkdir -p "$kept"
      cp "$run/config.json" "$run/stats.csv" "$kept/"
      xz -9c "$run/checkpoint.json" >"$kept/checkpoint.json.xz"
      echo "loading_factorial: saved $(basename "$run") at generation $(tail -n 1 "$kept/stats.csv" | cut -d, -f1)"
    done
    ;;
  report)
    table_head "| launch | fitness mean | bank | T_eval (s) | seed | generation | best fitness | the best three: loading (g/cm²) | mass (kg) | frequency (Hz) |"
    runs | while read -r launch mean bank seed teval; do
      run="runs/loading/$(name "$launch" "$mean" "$bank" "$seed" "$teval")"
      finished "$run" || continue
      "$FLYER" best "$run" --top 3 --out "$work/$(basename "$run")" --prefix B >/dev/null
      cols=$(for g in "$work/$(basename "$run")"/B*.json; do "$FLYER" info "$g" --json; done |
        python3 -c "
import json, sys
text, at, docs = sys.stdin.read(), 0, []
while text[at:].strip():
    doc, at = json.JSONDecoder().raw_decode(text, len(text) - len(text[at:].lstrip()))
    docs.append(doc)
f = lambda k, d: ', '.join(format(j[k], d) for j in docs)
print(f'{f(\"wing_loading_g_cm2\", \".2f\")} | {f(\"mass_kg\", \".2f\")} | {f(\"frequency_hz\", \".2f\")}')")
      last=$(tail -n 1 "$run/stats.csv")
      echo "| $launch | $mean | $bank | $teval | $seed | $(echo "$last" | cut -d, -f1) | $(echo "$last" | cut -d, -f3) | $cols |"
    done
    ;;
  lateral)
    table_head "| launch | fitness mean | bank | T_eval (s) | seed | best (id, fitness) | 120 s level | banked 2° | banked 10° | 100 N·m roll, 60 s after |"
    runs | while read -r launch mean bank seed teval; do
      run="runs/loading/$(name "$launch" "$mean" "$bank" "$seed" "$teval")"
      finished "$run" || continue
      best=$("$FLYER" best "$run" --top 1 --out "$work/$(basename "$run")" --prefix B |
        awk '$1 == "B1" {print "id " $2 ", " $4}')
      cells=$(python3 tools/robustness.py --flyer "$FLYER" "$work/$(basename "$run")/B1.json")
      echo "| $launch | $mean | $bank | $teval | $seed | $best $cells"
    done
    ;;
  *) echo "usage: tools/loading_factorial.sh resume|save|report|lateral" >&2; exit 2 ;;
esac

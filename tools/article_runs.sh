#!/usr/bin/env bash
# The article-setting runs (docs/RUNS.md), one after another across sessions: two seeds per
# species at flyer evolve's defaults (400 creatures on 20x20, 200 matings, 45 s evaluations,
# 150 generations). The first runs at the article's setting (article-{medium,heavy,small}-s1,
# level launches) are kept in docs/results/article/ as they ended.
#   tools/article_runs.sh resume   restore each run from docs/results/article/ when runs/ lacks
#                                  it, then run the unfinished ones in order (medium, heavy,
#                                  small; seed 1, then seed 2), niced, on 2 threads;
#                                  start it with nohup ... &
#   tools/article_runs.sh save     keep each run's config, stats, latest checkpoint (xz) and
#                                  each generation's best (best.tar.xz) in
#                                  docs/results/article/RUN/ for the next session
#   tools/article_runs.sh status   the generation each run stands at
#   tools/article_runs.sh pick SPECIES [OPTION...]
#                                  the species' new creatures (the article-runs issue, item 4):
#                                  flyer best over its two seeds' finished runs, four distinct
#                                  skeletons that meet the shipping rule and fly the 120 s
#                                  launched banked 2 deg, written with what best printed to
#                                  docs/results/article/picks/SPECIES/; OPTIONs go to flyer best
#                                  after these (a shorter rule, say: the last one given counts)
# FLYER names the program (default build/apps/flyer/flyer); ARTICLE_GENERATIONS the generations
# a run is finished at (default 150; tests/cli/test_article_runs.sh runs shorter ones). A run keeps one build: when
# docs/results/article/RUN/BUILD names a commit, runs/bin/RUN is that commit's flyer (built
# from a worktree of that commit when this machine lacks it) and resumes the run. A run
# that starts here keeps the build it starts with: its commit goes to BUILD, the program to
# runs/bin/RUN (commit the BUILD file before the session ends; `save` does its folder).
set -euo pipefail
cd "$(dirname "$0")/.."
FLYER="${FLYER:-build/apps/flyer/flyer}"
# RUN:SPECIES:SEED[:OPTION]: article2-medium-s1-eq14 is the medium species' seed 1 (eq. (14),
# the default); article2-medium-s1, last, is the same seed launched at the species' height, the
# launch compared at the article's setting (docs/RESULTS.md, "The wing loading and eq. (14)'s
# launch"), finished after the runs the creatures come from.
RUNS=(article2-medium-s1-eq14:medium:1:--launch=eq14 article2-medium-s2:medium:2
  article2-heavy-s1:heavy:1 article2-heavy-s2:heavy:2 article2-small-s1:small:1
  article2-small-s2:small:2 article2-medium-s1:medium:1:--launch=fixed)
GENERATIONS="${ARTICLE_GENERATIONS:-150}"

# generation RUN: the generation of runs/RUN's checkpoint (-1 when there is none).
generation() {
  local f="runs/$1/checkpoint.json"
  [ -f "$f" ] || { echo -1; return; }
  /usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["generation"])' "$f"
}

restore() {
  local run="$1" kept="docs/results/article/$1"
  [ -f "runs/$run/checkpoint.json" ] && return 0
  [ -f "$kept/checkpoint.json.xz" ] || return 0
  echo "article_runs: restoring runs/$run from $kept"
  mkdir -p "runs/$run"
  cp "$kept/config.json" "$kept/stats.csv" "runs/$run/"
  [ -f "$kept/best.tar.xz" ] && xz -dc "$kept/best.tar.xz" | tar -C "runs/$run" -xf -
  xz -dc "$kept/checkpoint.json.xz" >"runs/$run/checkpoint.json.tmp"
  mv "runs/$run/checkpoint.json.tmp" "runs/$run/checkpoint.json"
}

# build_at COMMIT DEST: flyer built from COMMIT in a worktree of its own (/tmp/flyer-COMMIT),
# copied to DEST: how a machine without a run's binary gets it back.
build_at() {
  local commit="$1" dest="$2" tree="/tmp/flyer-$1"
  echo "article_runs: building flyer at $commit for $dest (minutes)"
  [ -d "$tree" ] || git worktree add --detach "$tree" "$commit" >/dev/null
  cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release -DFLYER_BENCH=OFF >/dev/null
  cmake --build "$tree/build" --target flyer -j "$(nproc)" >/dev/null
  "$tree/build/apps/flyer/flyer" --version | grep -q "git $commit)" || {
    echo "article_runs: $tree/build/apps/flyer/flyer is not the build of $commit" >&2
    exit 1
  }
  mkdir -p "$(dirname "$dest")"
  cp "$tree/build/apps/flyer/flyer" "$dest"
}

mkdir -p runs
case "${1:-status}" in
resume)
  for entry in "${RUNS[@]}"; do
    IFS=: read -r run species seed option <<<"$entry"
    restore "$run"
    g=$(generation "$run")
    if [ "$g" -ge "$GENERATIONS" ]; then
      echo "article_runs: $run finished (generation $g)"
      continue
    fi
    program="$FLYER"
    if [ -f "docs/results/article/$run/BUILD" ]; then
      program="runs/bin/$run"
      [ -x "$program" ] || build_at "$(cat "docs/results/article/$run/BUILD")" "$program"
    fi
    if [ "$g" -ge 0 ]; then
      echo "article_runs: resuming $run at generation $g with $program ($(date -u +%FT%TZ))"
      nice -n 15 "$program" evolve --resume "runs/$run" --threads 2 >>"runs/$run.log" 2>&1
    else
      # A new run keeps the build of the commit checked out, made in a worktree of its own so
      # that edits not yet committed cannot reach it: its commit in BUILD, its program in
      # runs/bin/RUN.
      commit="$(git describe --always --abbrev=7 HEAD)"
      build_at "$commit" "runs/bin/$run"
      mkdir -p "docs/results/article/$run"
      echo "$commit" >"docs/results/article/$run/BUILD"
      program="runs/bin/$run"
      echo "article_runs: starting $run (seed $seed, build $commit, $(date -u +%FT%TZ))"
      nice -n 15 "$program" evolve --species "$species" --population 400 \
        --generations "$GENERATIONS" --eval-seconds 45 --seed "$seed" --threads 2 \
        ${option:+"$option"} --out "runs/$run" >>"runs/$run.log" 2>&1
    fi
    g=$(generation "$run")
    echo "article_runs: $run at generation $g ($(date -u +%FT%TZ))"
    if [ "$g" -lt "$GENERATIONS" ]; then
      echo "article_runs: $run stopped before generation $GENERATIONS (see runs/$run.log)" >&2
      exit 1
    fi
  done
  ;;
save)
  for entry in "${RUNS[@]}"; do
    run="${entry%%:*}"
    [ -f "runs/$run/checkpoint.json" ] && [ -f "runs/$run/stats.csv" ] || continue
    kept="docs/results/article/$run"
    mkdir -p "$kept"
    # The run writes stats.csv, then renames the checkpoint into place: copy both from the same
    # generation (stats.csv has a header and a row per generation from 0).
    for _ in 1 2 3 4 5 6 7 8 9 10; do
      g=$(generation "$run")
      cp "runs/$run/checkpoint.json" "$kept/checkpoint.json.tmp"
      cp "runs/$run/stats.csv" "$kept/stats.csv.tmp"
      [ "$(($(wc -l <"$kept/stats.csv.tmp") - 2))" = "$g" ] && [ "$(generation "$run")" = "$g" ] &&
        break
      sleep 5
    done
    cp "runs/$run/config.json" "$kept/"
    mv "$kept/stats.csv.tmp" "$kept/stats.csv"
    # Each generation's best (best/gen_NNNN.json): the run's history, as the stats are.
    tar -C "runs/$run" -cf - best | xz -9 >"$kept/best.tar.xz.tmp"
    mv "$kept/best.tar.xz.tmp" "$kept/best.tar.xz"
    xz -9c "$kept/checkpoint.json.tmp" >"$kept/checkpoint.json.xz.tmp"
    rm "$kept/checkpoint.json.tmp"
    mv "$kept/checkpoint.json.xz.tmp" "$kept/checkpoint.json.xz"
    echo "article_runs: kept $run at generation $(generation "$run") in $kept"
  done
  ;;
pick)
  species="${2:?usage: tools/article_runs.sh pick small|medium|heavy [OPTION...]}"
  shift 2
  runs=()
  for entry in "${RUNS[@]}"; do
    IFS=: read -r run sp _ option <<<"$entry"
    # The fixed-launch comparison run is not one the creatures come from.
    [ "$sp" = "$species" ] && [ "$option" != --launch=fixed ] || continue
    restore "$run"
    g=$(generation "$run")
    [ "$g" -ge "$GENERATIONS" ] || {
      echo "article_runs: $run stands at generation $g of $GENERATIONS" >&2
      exit 1
    }
    runs+=("runs/$run")
  done
  [ "${#runs[@]}" -gt 0 ] || { echo "article_runs: no runs of species '$species'" >&2; exit 2; }
  out="docs/results/article/picks/$species"
  rm -rf "$out.tmp" && mkdir -p "$out.tmp"
  prefix=$(echo "${species:0:1}" | tr a-z A-Z)
  "$FLYER" best "${runs[@]}" --top 4 --qualified --designs skeleton --banked-cruise 2 \
    --candidates 40 --threads 2 --out "$out.tmp" --prefix "$prefix" "$@" >"$out.tmp/picks.txt" 2>&1 ||
    {
      status=$?  # flyer best refused or failed: what it said, and no picks folder
      cat "$out.tmp/picks.txt" >&2
      rm -rf "$out.tmp"
      exit "$status"
    }
  sed -i "s|$out.tmp|$out|g" "$out.tmp/picks.txt"  # the folder it was written to is renamed
  rm -rf "$out" && mv "$out.tmp" "$out"
  cat "$out/picks.txt"
  ;;
status)
  for entry in "${RUNS[@]}"; do
    run="${entry%%:*}"
    echo "$run: generation $(generation "$run") of $GENERATIONS"
  done
  ;;
*)
  echo "usage: tools/article_runs.sh resume|save|status|pick SPECIES" >&2
  exit 2
  ;;
esac

#!/usr/bin/env bash
# Installs what is missing, builds flyer, then runs the main job end to end on a small default
# (about three minutes on two cores once built): the shipped creatures simulated, a small medium-species
# population evolved, its best creature's flight rendered to an MP4, a still and a film strip,
# its table row written, and the shipping rule tried on it and on the shipped M1. Everything
# goes to out/demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
echo "== tools/demo.sh: installing what is missing (Debian packages; minutes on a fresh machine)"
tools/bootstrap.sh
build="${FLYER_BUILD_DIR:-build}"
export CMAKE_GENERATOR="${CMAKE_GENERATOR:-Ninja}"  # for a new build folder (as tools/test.sh)
echo "== tools/demo.sh: configuring $build (Release)"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
echo "== tools/demo.sh: building flyer on $(nproc) cores (about 3 minutes the first time)"
if [ -t 1 ]; then
  cmake --build "$build" -j "$(nproc)" --target flyer  # the build's progress, on a terminal
else
  cmake --build "$build" -j "$(nproc)" --target flyer >"$build/demo-build.log" 2>&1 ||
    { cat "$build/demo-build.log"; exit 1; }
fi
flyer="$build/apps/flyer/flyer"
out="out/demo"
mkdir -p "$out"

echo "== the shipped creatures, 10 s each"
printf '%-8s %-8s %-10s %8s %9s %9s %16s\n' species creature end flight_s speed_m_s v_mp_m_s "altitude_m"
for species in small medium heavy; do
  for kind in glider flapper; do
    name="$species-$kind"
    "$flyer" simulate "assets/creatures/$species/$kind.json" --seconds 10 --out "$out/$name.rec" \
      --csv "$out/$name.csv" --json >"$out/$name.json"
    python3 - "$out/$name.json" "$species" "$kind" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]:<8} {sys.argv[3]:<8} {j['end_reason']:<10} {j['flight_time_s']:8.2f} "
      f"{j['mean_speed_m_s']:9.2f} {j['v_mp_m_s']:9.2f} "
      f"{j['altitude_start_m']:7.2f} -> {j['altitude_end_m']:5.2f}")
PY
  done
done
echo "(gliders glide down from the eq. (14) launch height and reach the ground: end \"crashed\")"

echo
# Launched at the species' 10 m (--launch fixed; evolve's default is eq. (14)'s height), seed
# 3's 50 generations breed a best that flies 11.6 s of its 20 s evaluation, converged (flyer
# converge --seconds 20 passes it); at this size every seed's best crashes within 20 s (seeds
# 1-8: 6.6-13.6 s; seeds 4, 6 and 8 before the 10 s movie ends). At eq. (14)'s heights the
# demo takes twice as long and its best does not converge.
echo "== evolving 36 medium creatures for ${FLYER_DEMO_GENERATIONS:-50} generations (20 s evaluations; under a minute on two cores)"
rm -rf "$out/run"
"$flyer" evolve --species medium --grid 6x6 --generations "${FLYER_DEMO_GENERATIONS:-50}" \
  --eval-seconds 20 --seed 3 --launch fixed --out "$out/run" 2>"$out/evolve.log"
"$flyer" best "$out/run" --top 1 --out "$out" --prefix best | tail -n 2

echo
echo "== rendering the best creature's flight"
"$flyer" simulate "$out/best1.json" --seconds 10 --out "$out/best.rec" --json >"$out/best.json"
"$flyer" render "$out/best.rec" --out "$out/best.mp4" | tail -n 1
# A creature that crashes early is still shown: the still mid-flight, the strip over what it flew.
flown=$(python3 -c "import json; print(json.load(open('$out/best.json'))['steps'])")
"$flyer" render "$out/best.rec" --still "$out/best.png" \
  --at "$(python3 -c "print(min(5.0, 0.5 * $(python3 -c "import json; print(json.load(open('$out/best.json'))['flight_time_s'])")))")" | tail -n 1
"$flyer" filmstrip "$out/best.rec" --every $(( flown / 8 > 10 ? 10 : (flown / 8 > 0 ? flown / 8 : 1) )) \
  --count 8 --out "$out/best_strip.png" | tail -n 1
"$flyer" table "$out/run" --top 1 --markdown "$out/table.md" --csv "$out/table.csv"
cat "$out/table.md"

echo
echo "== the shipping rule (flyer qualify): a 120 s flight at its sub-steps and twice them, its first 45 s the evaluation"
echo "-- M1, from the article-setting medium runs, bred launched banked 5 deg (docs/RESULTS.md); the"
echo "   120 s flight flown again launched banked 2 deg (--banked-cruise 2), as M1-M4 are shipped:"
"$flyer" qualify assets/creatures/medium/M1.json --banked-cruise 2
echo "-- the demo's best, bred in minutes: it crashes within its 20 s evaluation, let alone the rule's 45 and 120 s:"
"$flyer" qualify "$out/best1.json" || [ $? -eq 3 ]  # 3: it does not qualify, as expected

echo
echo "outputs in $out/:"
echo "  *.rec, *.csv, *.json   recordings, trajectories and summaries of the shipped creatures"
echo "  run/                   the evolution: stats.csv, best/, hall_of_fame.json, checkpoint.json"
echo "  best1.json             the best evolved genome"
echo "  best.mp4 best.png best_strip.png   its flight: movie, still and film strip"
echo "  table.md table.csv     its row of the article's Tables 2 and 3"

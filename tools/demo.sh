#!/usr/bin/env bash
# Installs what is missing, builds flyer, then simulates the shipped glider and flapper of each
# species for 10 s: recordings and trajectory CSVs go to out/demo/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
tools/bootstrap.sh
build="${FLYER_BUILD_DIR:-build}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)" --target flyer >/dev/null
flyer="$build/tools/flyer/flyer"
out="out/demo"
mkdir -p "$out"

printf '%-8s %-8s %-10s %8s %9s %9s %16s\n' species creature end flight_s speed_m_s v_mp_m_s "altitude_m"
for species in small medium heavy; do
  for kind in glider flapper; do
    genome="assets/creatures/$species/$kind.json"
    name="$species-$kind"
    "$flyer" simulate "$genome" --seconds 10 --out "$out/$name.rec" --csv "$out/$name.csv" \
      --json >"$out/$name.json"
    python3 - "$out/$name.json" "$species" "$kind" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]:<8} {sys.argv[3]:<8} {j['end_reason']:<10} {j['flight_time_s']:8.2f} "
      f"{j['mean_speed_m_s']:9.2f} {j['v_mp_m_s']:9.2f} "
      f"{j['altitude_start_m']:7.2f} -> {j['altitude_end_m']:5.2f}")
PY
  done
done
echo
echo "(gliders glide down from the eq. (14) launch height and reach the ground: end \"crashed\")"
echo
echo "outputs in $out/:"
echo "  *.rec   flight recordings (docs/FORMATS.md)"
echo "  *.csv   trajectories: centre of mass, wingtips, attitude, joint angles and torques"
echo "  *.json  flight summaries"

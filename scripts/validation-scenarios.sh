#!/usr/bin/env bash
# Makes the validation set that issue 10's variants were mostly chosen on (bench/RESULTS.md): per
# benchmark map, the scenarios that `lnslab gen scen --seed 901..904` generates at the map's
# medium agent count (never the benchmark's random-1..25), in maps/validation/ beside a link to
# the map ($LNSLAB_MAPS, default ../shared/maps, relative to the source tree; the maps are
# third-party data and not copied). bench/plans/validation-60s-medium.json runs on these files:
# run this first.
#   scripts/validation-scenarios.sh        (again: keeps the scenarios already made)
set -euo pipefail
cd "$(dirname "$0")/.."
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps="$(realpath "${LNSLAB_MAPS:-../shared/maps}")"
out=maps/validation
mkdir -p "$out"

source scripts/benchmark-rows.sh
for row in "${benchmark_rows[@]}"; do
  read -r map agents _ <<<"$row"
  if [ ! -f "$maps/$map.map" ]; then
    echo "validation-scenarios: no $maps/$map.map (set LNSLAB_MAPS to the MovingAI maps)" >&2
    exit 1
  fi
  ln -sfn "$maps/$map.map" "$out/$map.map"
  for seed in 901 902 903 904; do
    scen="$out/$map-$seed.scen"
    if [ ! -f "$scen" ]; then  # written whole or not at all, so an interrupted run is not kept
      "$lnslab" gen scen --map "$maps/$map.map" --agents "$agents" --seed "$seed" --out "$scen.part"
      mv "$scen.part" "$scen"
    fi
  done
done
echo "validation set in $out"

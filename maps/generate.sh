#!/usr/bin/env bash
# Regenerates lnslab's own bundled instances in this folder with `lnslab gen` (deterministic).
#   maps/generate.sh [path/to/lnslab]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
lnslab="${1:-$here/../build/native/native/lnslab}"
cd "$here"
"$lnslab" gen map --type random --width 32 --height 32 --obstacles 15 --seed 1 --out lnslab-random-32-32-15.map
"$lnslab" gen map --type empty --width 16 --height 16 --out lnslab-empty-16-16.map
"$lnslab" gen map --type warehouse --shelf-length 6 --shelf-columns 6 --shelf-rows 8 --margin 6 \
  --out lnslab-warehouse-6-8-6.map
for map in lnslab-random-32-32-15 lnslab-empty-16-16 lnslab-warehouse-6-8-6; do
  agents=200
  [ "$map" = lnslab-empty-16-16 ] && agents=100
  for seed in 1 2; do
    "$lnslab" gen scen --map "$map.map" --agents "$agents" --seed "$seed" --out "$map-$seed.scen"
  done
done

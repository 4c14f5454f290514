#!/usr/bin/env bash
# Trains the contextual bandit's priors shipped in maps/models/<map>-contextual.json: per benchmark
# map, $SCENES (default 4) scenarios that `lnslab gen scen --seed <700 + i>` generates at the map's
# medium agent count (never the benchmark's random-1..25), each solved for $ITERATIONS (default
# 30000) LNS iterations from its LNS2 solution with --contextual-memory 1 (nothing forgotten) and
# the bandit's other defaults (its pairs must be those of the runs that use the prior).
# Each run starts from the evidence of the runs before it (--model, its weight unlimited) and
# saves the sum (--save-learned), so the last run's file is the prior. Console output goes to
# maps/models/logs/<map>-contextual.txt. Needs the MovingAI maps ($LNSLAB_MAPS, default ../shared/maps).
#   scripts/train-contextual-priors.sh [map ...]     (default: all six)
# A prior already in maps/models/ is kept; FORCE=1 trains it again.
set -euo pipefail
cd "$(dirname "$0")/.."
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps="${LNSLAB_MAPS:-../shared/maps}"
out=maps/models
scenes="${SCENES:-4}"
iterations="${ITERATIONS:-30000}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out/logs"

source scripts/benchmark-rows.sh
wanted=("$@")
for row in "${benchmark_rows[@]}"; do
  read -r map agents _ <<<"$row"
  if [ ${#wanted[@]} -gt 0 ] && [[ ! " ${wanted[*]} " =~ " $map " ]]; then continue; fi
  name="$map-contextual"
  if [ -f "$out/$name.json" ] && [ "${FORCE:-0}" != 1 ]; then echo "$name: kept"; continue; fi
  echo "$(date -u +%FT%TZ) training $name: $scenes scenes x $iterations iterations at $agents agents"
  log="$out/logs/$name.txt"
  : >"$log"
  prior=()
  for i in $(seq 1 "$scenes"); do
    scen="$work/$map-$i.scen"
    "$lnslab" gen scen --map "$maps/$map.map" --agents "$agents" --seed $((700 + i)) --out "$scen" >>"$log"
    "$lnslab" solve --map "$maps/$map.map" --scen "$scen" --agents "$agents" --init lns2 --strategy contextual \
      --contextual-memory 1 --contextual-prior-weight 1e15 "${prior[@]}" --max-iterations "$iterations" \
      --save-learned "$work/$name-$i.json" >>"$log" 2>&1 </dev/null
    prior=(--model "$work/$name-$i.json")
    grep "^final" "$log" | tail -n 1
  done
  mv "$work/$name-$scenes.json" "$out/$name.json"
done

#!/usr/bin/env bash
# Trains the SVM-LNS models shipped in maps/models/, one after another at a low priority ($NICE, 10):
# per benchmark map one for `--strategy svm` (the paper's unified setting: lnslab's best
# rule-based strategy and size on the map, at its medium agent count) and one for
# `--strategy ori-svm` (Huang et al.'s setting and agent counts). Each run writes
# maps/models/<map>-<strategy>.json, its per-iteration CSV and its console output to
# maps/models/logs/. Needs the MovingAI maps ($LNSLAB_MAPS, default ../shared/maps).
#   scripts/train-svm-models.sh [map ...]     (default: all six)
# A model already in maps/models/ is kept; FORCE=1 trains it again.
set -euo pipefail
cd "$(dirname "$0")/.."
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps="${LNSLAB_MAPS:-../shared/maps}"
out=maps/models
mkdir -p "$out/logs"

source scripts/benchmark-rows.sh
wanted=("$@")
for setting in unified ori; do
  for row in "${benchmark_rows[@]}"; do
    read -r map agents base size ori_agents _ <<<"$row"
    if [ ${#wanted[@]} -gt 0 ] && [[ ! " ${wanted[*]} " =~ " $map " ]]; then continue; fi
    if [ "$setting" = unified ]; then
      name="$map-svm"
      args=(--agents "$agents" --base "$base" --size "$size")
    else
      name="$map-ori-svm"
      args=(--agents "$ori_agents" --setting ori)
    fi
    if [ -f "$out/$name.json" ] && [ "${FORCE:-0}" != 1 ]; then echo "$name: kept"; continue; fi
    echo "$(date -u +%FT%TZ) training $name"
    # One failed model (e.g. no initial solution) does not stop the others.
    /usr/bin/time -f "$name: %e s wall, %U s user" nice -n "${NICE:-10}" "$lnslab" train svm --map "$maps/$map.map" "${args[@]}" \
      --out "$out/$name.json" --log "$out/logs/$name.csv" >"$out/logs/$name.txt" 2>&1 </dev/null || true
    tail -n 2 "$out/logs/$name.txt"
  done
done

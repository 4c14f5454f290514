#!/usr/bin/env bash
# Trains the Neural-LNS models shipped in maps/models/ (`--strategy nns`, the paper's unified
# setting: the candidates of the map's SVM base strategy and size, at its medium agent count).
# Per map: `lnslab collect` of 24 generated scenes (seeds 1000-1023) x 40 iterations into
# $NNS_DATA (default build/nns-data; --resume keeps what is there), then `lnslab train nns`
# validating on the last 4 scenes, writing maps/models/<map>-nns.json, its weights <map>-nns.pt
# and its console output maps/models/logs/<map>-nns.txt. Needs the MovingAI maps ($LNSLAB_MAPS,
# default ../shared/maps) and a native build with LibTorch.
#   scripts/train-nns-models.sh [map ...]     (default: empty-32-32 random-32-32-20)
# A model already in maps/models/ is kept; FORCE=1 trains it again. STEPS (default 400) and
# THREADS (LibTorch threads, default 1: two maps can train side by side) tune the training.
set -euo pipefail
cd "$(dirname "$0")/.."
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps="${LNSLAB_MAPS:-../shared/maps}"
data="${NNS_DATA:-build/nns-data}"
out=maps/models
mkdir -p "$out/logs" "$data"

# map, agents (the SVM models' unified rows in train-svm-models.sh)
rows=(
  "empty-32-32 400"
  "random-32-32-20 250"
)
wanted=("$@")
for row in "${rows[@]}"; do
  read -r map agents <<<"$row"
  if [ ${#wanted[@]} -gt 0 ] && [[ ! " ${wanted[*]} " =~ " $map " ]]; then continue; fi
  name="$map-nns"
  if [ -f "$out/$name.json" ] && [ "${FORCE:-0}" != 1 ]; then echo "$name: kept"; continue; fi
  echo "$(date -u +%FT%TZ) collecting $map"
  "$lnslab" collect --map "$maps/$map.map" --agents "$agents" --scenes 24 --iterations 40 \
    --out "$data/$map.nns" --resume </dev/null
  echo "$(date -u +%FT%TZ) training $name"
  /usr/bin/time -f "$name: %e s wall, %U s user, %S s system" "$lnslab" train nns --data "$data/$map.nns" \
    --validation-scenes 4 --steps "${STEPS:-400}" --validate-every 50 --threads "${THREADS:-1}" \
    --out "$out/$name.json" >"$out/logs/$name.txt" 2>&1 </dev/null || true
  rm -f "$out/$name.ckpt"  # the resumable checkpoint is not shipped
  tail -n 2 "$out/logs/$name.txt"
done

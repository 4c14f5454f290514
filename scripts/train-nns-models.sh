#!/usr/bin/env bash
# Trains the Neural-LNS models shipped in maps/models/ (`--strategy nns`, the paper's unified
# setting: the candidates of the map's SVM base strategy and size, at its medium agent count).
# Per map, in $NNS_DATA (default build/nns-data; every step keeps what is already there):
#   1. `lnslab collect` of 24 generated scenes (seeds 1000-1023) x 40 iterations, the state
#      advancing with the best candidate (the paper's collection): <map>.nns;
#   2. `lnslab train nns` on it, validating on its last 4 scenes: maps/models/<map>-nns-oracle.json
#      (kept, and shipped: the network the paper's collection gives, to compare);
#   3. `lnslab collect` of 24 more scenes (seeds 2000-2023) along that network's own picks
#      (`--model ... --advance model`: the states NNS visits when it runs, which the oracle's
#      trajectory leaves behind; one round of DAgger): <map>-along-model.nns;
#   4. `lnslab train nns` on both, validating on the last 4 scenes of the second, writing
#      maps/models/<map>-nns.json, its weights <map>-nns.pt and its console output
#      maps/models/logs/<map>-nns.txt (step 2's in <map>-nns-oracle.txt).
# Needs the MovingAI maps ($LNSLAB_MAPS, default ../shared/maps) and a native build with LibTorch.
#   scripts/train-nns-models.sh [map ...]     (default: empty-32-32 random-32-32-20)
# A model already in maps/models/ is kept; FORCE=1 trains it again. STEPS (default 400) and
# THREADS (LibTorch threads, default 1: two maps can train side by side) tune the trainings.
# SETTING=ori trains the `--strategy ori-nns` models instead, <map>-ori-nns.json: Yan & Wu's
# setting (`collect --ori`: their candidates, one PBS replan per label) at their agent counts (the
# rows' last column), Yan & Wu's collection only (steps 1 and 2), with SCENES (20) x ITERATIONS
# (25) states, since a PBS-labelled state costs 10-40x a PP-labelled one.
set -euo pipefail
cd "$(dirname "$0")/.."
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps="${LNSLAB_MAPS:-../shared/maps}"
data="${NNS_DATA:-build/nns-data}"
out=maps/models
mkdir -p "$out/logs" "$data"

source scripts/benchmark-rows.sh
wanted=("$@")
[ ${#wanted[@]} -gt 0 ] || wanted=(empty-32-32 random-32-32-20)
ori=0
[ "${SETTING:-unified}" = ori ] && ori=1
train_flags=(--validation-scenes 4 --steps "${STEPS:-400}" --validate-every 50 --threads "${THREADS:-1}")
# train <model path without .json> --data F...: one `lnslab train nns` with the settings above,
# its console output and times in logs/<model>.txt. The resumable checkpoint is dropped once the
# training has finished (it is not shipped) and kept when it stops early or fails; fails then (by
# the exit status: with FORCE=1 an older model file is there either way).
train() {
  local model="$1" log status=0
  shift
  log="$out/logs/$(basename "$model").txt"
  echo "$(date -u +%FT%TZ) training $(basename "$model")"
  /usr/bin/time -f "$(basename "$model"): %e s wall, %U s user, %S s system" "$lnslab" train nns "$@" \
    "${train_flags[@]}" --out "$model.json" >"$log" 2>&1 </dev/null || status=$?
  tail -n 2 "$log"
  [ "$status" = 0 ] || { echo "$(basename "$model"): not finished (exit $status); the same command resumes it" >&2; return 1; }
  rm -f "$model.ckpt"
}
for row in "${benchmark_rows[@]}"; do
  read -r map agents _ _ ori_agents _ <<<"$row"
  if [[ ! " ${wanted[*]} " =~ " $map " ]]; then continue; fi
  if [ "$ori" = 1 ]; then
    name="$map-ori-nns"
    if [ -f "$out/$name.json" ] && [ "${FORCE:-0}" != 1 ]; then echo "$name: kept"; continue; fi
    echo "$(date -u +%FT%TZ) collecting $map in Yan & Wu's setting along the best candidates"
    "$lnslab" collect --map "$maps/$map.map" --agents "$ori_agents" --ori --scenes "${SCENES:-20}" \
      --iterations "${ITERATIONS:-25}" --resume --out "$data/$map-ori.nns" </dev/null
    train "$out/$name" --data "$data/$map-ori.nns"
    continue
  fi
  name="$map-nns"
  if [ -f "$out/$name.json" ] && [ "${FORCE:-0}" != 1 ]; then echo "$name: kept"; continue; fi
  collect=("$lnslab" collect --map "$maps/$map.map" --agents "$agents" --scenes 24 --iterations 40 --resume)
  first="$out/$name-oracle"
  echo "$(date -u +%FT%TZ) collecting $map along the best candidates"
  "${collect[@]}" --out "$data/$map.nns" </dev/null
  [ -f "$first.json" ] || train "$first" --data "$data/$map.nns"
  echo "$(date -u +%FT%TZ) collecting $map along the picks of $first.json"
  "${collect[@]}" --first-seed 2000 --model "$first.json" --advance model --out "$data/$map-along-model.nns" </dev/null
  train "$out/$name" --data "$data/$map.nns" --data "$data/$map-along-model.nns"
done

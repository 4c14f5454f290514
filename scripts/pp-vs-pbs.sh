#!/usr/bin/env bash
# Reproduces the paper's PP-vs-PBS table (its Table 2): RandomWalk, neighborhood size 25, 60 s of
# core time, PP and PBS as replan solvers, random-1 of each map at the paper's agent counts.
#   scripts/pp-vs-pbs.sh [maps...]     (default: all six, in the paper's order)
# Environment: SECONDS_LIMIT (default 60), INIT (initial solver, default lns2),
# LNSLAB_MAPS (default ../shared/maps), LNSLAB (default build/native/native/lnslab), JOBS (default 1:
# parallel runs disturb each other's timing).
set -euo pipefail
cd "$(dirname "$0")/.."
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps_dir="${LNSLAB_MAPS:-../shared/maps}"
limit="${SECONDS_LIMIT:-60}"
init="${INIT:-lns2}"
declare -A counts=(
  [empty-32-32]="300 350 400 450 500" [random-32-32-20]="150 200 250 300 350"
  [warehouse-10-20-10-2-1]="150 200 250 300 350" [ost003d]="200 300 400 500 600"
  [den520d]="500 600 700 800 900" [Paris_1_256]="350 450 550 650 750")
maps=("$@")
[ ${#maps[@]} -gt 0 ] || maps=(empty-32-32 random-32-32-20 warehouse-10-20-10-2-1 ost003d den520d Paris_1_256)
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT

jobs=()
for map in "${maps[@]}"; do
  [ -n "${counts[$map]:-}" ] || { echo "unknown map $map" >&2; exit 2; }
  for n in ${counts[$map]}; do
    for replan in pp pbs; do
      jobs+=("$map $n $replan")
    done
  done
done
run() {
  set -- $1
  "$lnslab" solve --map "$maps_dir/$1.map" --scen "$maps_dir/$1-random-1.scen" --agents "$2" --seed 0 \
    --init "$init" --strategy random-walk --neighborhood-size 25 --time-limit "$limit" --replan "$3" \
    --out "$out/$1-$2-$3.json" >/dev/null 2>&1 || true
}
export -f run
export lnslab maps_dir init limit out
printf '%s\n' "${jobs[@]}" | xargs -P "${JOBS:-1}" -I{} bash -c 'run "{}"'

echo "Initial solver: $init; RandomWalk, M = 25, ${limit} s core time, random-1, seed 0"
echo
echo "| map | N | PP final delay | PBS final delay | PP iter (x1k) | PBS iter (x1k) | better |"
echo "|---|---|---|---|---|---|---|"
for map in "${maps[@]}"; do
  for n in ${counts[$map]}; do
    node -e '
      const fs = require("fs");
      const read = (f) => { try { return JSON.parse(fs.readFileSync(f, "utf8")); } catch { return null; } };
      const [map, n, pp, pbs] = [process.argv[1], process.argv[2], read(process.argv[3]), read(process.argv[4])];
      const delay = (j) => (j && j.final ? j.final.delay : null);
      const iters = (j) => (j && j.iterations !== undefined ? (j.iterations / 1000).toFixed(2) : "-");
      const a = delay(pp), b = delay(pbs);
      const better = a === null || b === null ? "-" : a < b ? "PP" : b < a ? "PBS" : "tie";
      console.log(`| ${map} | ${n} | ${a ?? "no solution"} | ${b ?? "no solution"} | ${iters(pp)} | ${iters(pbs)} | ${better} |`);
    ' "$map" "$n" "$out/$map-$n-pp.json" "$out/$map-$n-pbs.json"
  done
done

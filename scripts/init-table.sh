#!/usr/bin/env bash
# Initial-solver table (the paper's "Delays of the initial solutions"): for each of the six maps
# at its highest agent count, run `lnslab solve --init <solver> --time-limit 0` on random
# scenarios 1..20 and report solved count, mean and max time, and mean initial delay.
#   scripts/init-table.sh <solver> [scenarios=20] [init time limit=10]
# Environment: LNSLAB_MAPS (default ../shared/maps), LNSLAB (default build/native/native/lnslab),
# MAPS (space-separated subset of "map/agents" cases).
set -euo pipefail
cd "$(dirname "$0")/.."
solver="${1:?usage: $0 <solver> [scenarios] [time limit]}"
scenarios="${2:-20}"
limit="${3:-10}"
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps_dir="${LNSLAB_MAPS:-../shared/maps}"
cases="${MAPS:-empty-32-32/500 random-32-32-20/350 warehouse-10-20-10-2-1/350 ost003d/600 den520d/900 Paris_1_256/750}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "| map/agents | solver | solved | mean time s | max time s | mean initial delay |"
echo "|---|---|---|---|---|---|"
for c in $cases; do
  map="${c%/*}"
  agents="${c#*/}"
  for s in $(seq 1 "$scenarios"); do
    "$lnslab" solve --map "$maps_dir/$map.map" --scen "$maps_dir/$map-random-$s.scen" --agents "$agents" --seed 0 \
      --init "$solver" --init-time-limit "$limit" --time-limit 0 --out "$out/$map-$s.json" >/dev/null 2>&1 || true
  done
  node -e '
    const fs = require("fs");
    const [dir, map, agents, solver, n] = process.argv.slice(1);
    let solved = 0, time = 0, maxTime = 0, delay = 0;
    for (let s = 1; s <= Number(n); s++) {
      let j;
      try { j = JSON.parse(fs.readFileSync(`${dir}/${map}-${s}.json`, "utf8")); } catch { continue; }
      if (!j.initial.solved || j.valid !== true) continue;
      solved++; time += j.initial.time_s; maxTime = Math.max(maxTime, j.initial.time_s); delay += j.initial.delay;
    }
    const mean = (x) => (solved ? (x / solved).toFixed(3) : "-");
    console.log(`| ${map}/${agents} | ${solver} | ${solved}/${n} | ${mean(time)} | ${maxTime.toFixed(3)} | ${solved ? (delay / solved).toFixed(1) : "-"} |`);
  ' "$out" "$map" "$agents" "$solver" "$scenarios"
done

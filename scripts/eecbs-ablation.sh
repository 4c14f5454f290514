#!/usr/bin/env bash
# EECBS's reasoning techniques, before and after: the initial solve of each map at its medium agent
# count (random-1, seed 0, 10 s) with the defaults, without bypassing and without target reasoning.
# Prints solved, seconds, initial delay, high-level expansions and focal A* expansions per case.
#   scripts/eecbs-ablation.sh [scenario=1]
# Environment: LNSLAB_MAPS (default ../shared/maps), LNSLAB (default build/native/native/lnslab).
# Timed: run it on a quiet machine.
set -euo pipefail
cd "$(dirname "$0")/.."
scenario="${1:-1}"
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps_dir="${LNSLAB_MAPS:-../shared/maps}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
echo "| map/agents | variant | solved | seconds | initial delay | high-level expansions | low-level expansions |"
echo "|---|---|---|---:|---:|---:|---:|"
for c in empty-32-32/400 random-32-32-20/250 warehouse-10-20-10-2-1/250 ost003d/400 den520d/700 Paris_1_256/550; do
  map="${c%/*}"
  agents="${c#*/}"
  for variant in "defaults" "--eecbs-bypass no" "--eecbs-target-reasoning no"; do
    args=()
    [ "$variant" = defaults ] || read -r -a args <<<"$variant"
    "$lnslab" solve --map "$maps_dir/$map.map" --scen "$maps_dir/$map-random-$scenario.scen" --agents "$agents" \
      --seed 0 --init eecbs --time-limit 0 "${args[@]}" --out "$out/r.json" >/dev/null 2>&1 || true
    node -e '
      const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).initial;
      const [c, variant] = process.argv.slice(2);
      console.log(`| ${c} | ${variant} | ${j.solved ? "yes" : "no"} | ${j.time_s.toFixed(2)} | ${j.solved ? j.delay : "-"} | ${j.attempts} | ${j.planner_expansions} |`);
    ' "$out/r.json" "$c" "$variant"
  done
done

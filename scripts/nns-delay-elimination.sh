#!/usr/bin/env bash
# The paper's check of its NNS reproduction (table "Reproduced and reported metrics", right half):
# the delay eliminated by 100 LNS iterations with PBS replanning, in Yan & Wu's setting and agent
# counts. Per map and scenario random-1..5: one initial solution (--init, default lns2, seed 0),
# then 100 iterations from it of
#   - the setting's own candidate strategy alone (random M 50 on empty-32-32, random-walk M 10 on
#     ost003d, M 25 elsewhere: what ori-nns proposes, without the network's choice), and
#   - `--strategy ori-nns` with maps/models/<map>-ori-nns.json, where that model exists,
# and prints a Markdown table of the means beside the paper's reproduced and reported figures.
# Iterations, not time, bound the LNS runs; only the initial solver's limit and the PBS replans'
# CPU-time cap are times, so the figures depend little on the machine's load.
#   scripts/nns-delay-elimination.sh [map ...]   (default: the paper's four maps)
# Needs the MovingAI maps ($LNSLAB_MAPS, default ../shared/maps); runs in $OUT (default
# build/nns-delay-elimination), keeping results already there.
set -euo pipefail
cd "$(dirname "$0")/.."
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps="${LNSLAB_MAPS:-../shared/maps}"
out="${OUT:-build/nns-delay-elimination}"
init="${INIT:-lns2}"
mkdir -p "$out"

# map base-strategy size paper-initial(reproduced/reported) paper-elimination(reproduced/reported);
# the agents are Yan & Wu's, the ori column of scripts/benchmark-rows.sh
rows=(
  "empty-32-32 random 50 3140.7/3200 2202/1850"
  "warehouse-10-20-10-2-1 random-walk 25 5731.8/5500 4908/4700"
  "ost003d random-walk 10 8690.4/8600 4585.1/5000"
  "den520d random-walk 25 20510.2/20500 12721.3/14500"
)
source scripts/benchmark-rows.sh
ori_agents() {
  local row
  for row in "${benchmark_rows[@]}"; do
    read -r name _ _ _ ori _ <<<"$row"
    [ "$name" = "$1" ] && { echo "$ori"; return; }
  done
}
wanted=("$@")
run=(--max-iterations 100 --time-limit none --replan pbs --seed 0)
field() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))$2)" "$1"; }
mean() { python3 -c "import sys; v=[float(x) for x in sys.argv[1:]]; print(f'{sum(v)/len(v):.1f}' if v else '-')" "$@"; }
# "eliminated (share of the initial delay)" from the mean initial delay $1 and the gains after it
eliminated() {
  local start=$1; shift
  [ $# -gt 0 ] || { echo "-"; return; }
  python3 -c "import sys; s=float(sys.argv[1]); v=[float(x) for x in sys.argv[2:]]; m=sum(v)/len(v); print(f'{m:.1f} ({100*m/s:.0f}%)')" "$start" "$@"
}

echo "| map/agents | initial delay ($init) | eliminated: candidate strategy alone | eliminated: ori-nns | paper: initial (reproduced/reported) | paper: eliminated (reproduced/reported) |"
echo "|---|---:|---:|---:|---:|---:|"
for row in "${rows[@]}"; do
  read -r map base size paper_initial paper_eliminated <<<"$row"
  if [ ${#wanted[@]} -gt 0 ] && [[ ! " ${wanted[*]} " =~ " $map " ]]; then continue; fi
  agents=$(ori_agents "$map")
  model="maps/models/$map-ori-nns.json"
  initial=() base_gain=() nns_gain=()
  for scenario in 1 2 3 4 5; do
    cell="$out/$map-$agents-$init-$scenario"
    scen="$maps/$map-random-$scenario.scen"
    common=(--map "$maps/$map.map" --scen "$scen" --agents "$agents")
    if [ ! -f "$cell.init.json" ]; then
      "$lnslab" solve "${common[@]}" --init "$init" --time-limit 0 --seed 0 --paths "$cell.paths" \
        --out "$cell.init.json.tmp" >/dev/null
      mv "$cell.init.json.tmp" "$cell.init.json"
    fi
    start=$(field "$cell.init.json" "['final']['delay']")
    initial+=("$start")
    if [ ! -f "$cell.base.json" ]; then
      "$lnslab" solve "${common[@]}" --init-paths "$cell.paths" --strategy "$base" --neighborhood-size "$size" \
        "${run[@]}" --out "$cell.base.json.tmp" >/dev/null
      mv "$cell.base.json.tmp" "$cell.base.json"
    fi
    base_gain+=("$((start - $(field "$cell.base.json" "['final']['delay']")))")
    if [ -f "$model" ]; then
      if [ ! -f "$cell.nns.json" ]; then
        "$lnslab" solve "${common[@]}" --init-paths "$cell.paths" --strategy ori-nns --model "$model" \
          "${run[@]}" --out "$cell.nns.json.tmp" >/dev/null
        mv "$cell.nns.json.tmp" "$cell.nns.json"
      fi
      nns_gain+=("$((start - $(field "$cell.nns.json" "['final']['delay']")))")
    fi
  done
  start=$(mean "${initial[@]}")
  echo "| $map/$agents | $start | $(eliminated "$start" "${base_gain[@]}") | $(eliminated "$start" "${nns_gain[@]}") | $paper_initial | $paper_eliminated |"
done

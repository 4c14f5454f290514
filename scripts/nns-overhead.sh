#!/usr/bin/env bash
# Neural-LNS overheads at the highest agent counts (bench/RESULTS.md, issue 12), beside the
# paper's NNS and Ori-NNS rows: the proposition and prediction shares of the core time of
# `--strategy nns` (PP replans) and `--strategy ori-nns` (PBS replans), one run of
# SECONDS_PER_RUN (20) core seconds each on random-1..SCENARIOS (1) from its LNS2 solution.
# A map without a shipped model (maps/models/<map>-nns.json, <map>-ori-nns.json) is timed with a
# network of the same widths trained for one step on one collected state (made here, in
# $OUT/timing-models): a forward pass costs the same whatever the weights, so its shares are those
# of a trained network, though its choices are not (the table marks these rows "timing network").
# Timed: run it on a quiet machine, nothing else running. Results in $OUT (build/nns-overhead).
#   scripts/nns-overhead.sh [map ...]   (default: the six maps)
# Environment: LNSLAB (build/native/native/lnslab), LNSLAB_MAPS (../shared/maps).
set -euo pipefail
cd "$(dirname "$0")/.."
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps="${LNSLAB_MAPS:-../shared/maps}"
out="${OUT:-build/nns-overhead}"
seconds="${SECONDS_PER_RUN:-20}"
scenarios="${SCENARIOS:-1}"
mkdir -p "$out/runs" "$out/timing-models"

wanted=("$@")
source scripts/benchmark-rows.sh  # per map: the agents each network is trained at, and the highest count

# model <map> <strategy> <agents of its collection> [collect flags...]: the shipped model, else a
# timing network (collected and trained once).
model() {
  local map="$1" strategy="$2" agents="$3"
  shift 3
  local shipped="maps/models/$map-$strategy.json" timing="$out/timing-models/$map-$strategy.json"
  if [ -f "$shipped" ]; then echo "$shipped"; return; fi
  if [ ! -f "$timing" ]; then
    "$lnslab" collect --map "$maps/$map.map" --agents "$agents" --scenes 1 --iterations 1 "$@" \
      --out "$out/timing-models/$map-$strategy.nns" >/dev/null </dev/null
    "$lnslab" train nns --data "$out/timing-models/$map-$strategy.nns" --validation-scenes 0 --steps 1 \
      --out "$timing" >/dev/null </dev/null
  fi
  echo "$timing"
}

for row in "${benchmark_rows[@]}"; do
  read -r map unified_agents _ _ ori_agents highest <<<"$row"
  if [ ${#wanted[@]} -gt 0 ] && [[ ! " ${wanted[*]} " =~ " $map " ]]; then continue; fi
  for strategy in nns ori-nns; do
    if [ "$strategy" = nns ]; then file=$(model "$map" nns "$unified_agents"); else file=$(model "$map" ori-nns "$ori_agents" --ori); fi
    [ -f "$file" ] || { echo "$map $strategy: no network (making the timing network failed)" >&2; exit 1; }
    for s in $(seq 1 "$scenarios"); do
      json="$out/runs/$map-$highest-$strategy-$s.json"
      [ -s "$json" ] && continue  # already measured (delete $OUT/runs to measure again)
      # A failed run keeps its JSON (which says why) and leaves the table; a killed one leaves nothing.
      "$lnslab" solve --map "$maps/$map.map" --scen "$maps/$map-random-$s.scen" --agents "$highest" --seed 0 \
        --init lns2 --strategy "$strategy" --model "$file" --time-limit "$seconds" --out "$json.tmp" >/dev/null || true
      [ -s "$json.tmp" ] && mv "$json.tmp" "$json"
      echo "$json: $file" >>"$out/runs/models.txt"
    done
  done
done

/usr/bin/python3 - "$out" <<'EOF'
import glob, json, os, re, sys
out = sys.argv[1]
paper = {"nns": {"empty-32-32": "7.5 / 53.2", "random-32-32-20": "11.3 / 46.8", "warehouse-10-20-10-2-1": "16.7 / 47.6",
                 "ost003d": "7.6 / 13.1", "den520d": "16.3 / 27.8", "Paris_1_256": "34.8 / 29.3"},
         "ori-nns": {"empty-32-32": "8.4 / 1.4", "random-32-32-20": "4.7 / 3.4", "warehouse-10-20-10-2-1": "0.8 / 0.6",
                     "ost003d": "0.8 / 1.9", "den520d": "0.4 / 0.7", "Paris_1_256": "2.3 / 1.4"}}
used = {}
if os.path.exists(f"{out}/runs/models.txt"):
    for line in open(f"{out}/runs/models.txt"):
        json_file, model = line.strip().split(": ", 1)
        used[json_file] = model
lines = ["| map/agents | strategy | network | runs | proposition % | prediction % | replanning % | iterations per second | paper Prop / Pred % |",
         "|---|---|---|---|---:|---:|---:|---:|---|"]
for strategy in ("nns", "ori-nns"):
    for map, ref in paper[strategy].items():
        # <map>-<agents>-<strategy>-<scenario>.json exactly: "-nns-" is also part of "-ori-nns-"
        pattern = re.compile(rf"{re.escape(map)}-\d+-{re.escape(strategy)}-\d+\.json")
        files = sorted(f for f in glob.glob(f"{out}/runs/{map}-*.json") if pattern.fullmatch(os.path.basename(f)))
        runs = [(f, json.load(open(f))) for f in files]
        runs = [(f, r) for f, r in runs if r.get("core_time_s", 0) > 0]
        if not runs: continue
        share = lambda key: 100 * sum(r["overhead"][key] / r["core_time_s"] for _, r in runs) / len(runs)
        speed = sum(r["iterations_per_second"] for _, r in runs) / len(runs)
        network = "timing network" if "timing-models" in used.get(runs[0][0], "") else "shipped"
        lines.append(f"| {map}/{runs[0][1]['agents']} | {strategy} | {network} | {len(runs)} | {share('proposition_s'):.1f} | "
                     f"{share('prediction_s'):.1f} | {share('replan_s'):.1f} | {speed:.1f} | {ref} |")
open(f"{out}/overhead.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
EOF

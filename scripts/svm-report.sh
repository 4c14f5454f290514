#!/usr/bin/env bash
# The SVM-LNS figures of bench/RESULTS.md (issue 11), from the shipped models in maps/models/:
#   ranks      average rank of the predicted best among the candidates on the validation scenes,
#              as recorded in each model by `lnslab train svm` (nothing is run), beside the
#              paper's reproduced / reported ranks
#   overhead   proposition and prediction shares of the core time of --strategy svm at the
#              highest agent counts (scenarios 1..SCENARIOS), beside the paper's SVM row
#   (the 60 s comparison of svm, ori-svm and random-walk-prob is an evaluation plan:
#    lnslab eval bench/plans/svm-60s-medium.json, then lnslab report)
#   iterations delay against neighborhoods replanned, svm against its base strategy from the same
#              initial solution (random-1, medium agent counts; the paper's finding 3): CSV and a
#              figure per map. Every replanned candidate counts, as the published pipeline counts
#              them as iterations, so both runs get the same number of replans.
# `overhead` is timed (SECONDS_PER_RUN core seconds per run, one run at a time):
# run it on a quiet machine. Results go to $OUT (default build/svm-report): one markdown file per
# part and the raw JSON, CSV and PNG files.
#   scripts/svm-report.sh [part ...]          (default: all three)
# Environment: LNSLAB (build/native/native/lnslab), LNSLAB_MAPS (../shared/maps),
# SECONDS_PER_RUN (60), SCENARIOS (5), ITERATIONS (svm iterations of the `iterations` part, 1000),
# MAPS (the maps to run, default the six).
set -euo pipefail
cd "$(dirname "$0")/.."
lnslab="${LNSLAB:-build/native/native/lnslab}"
maps="${LNSLAB_MAPS:-../shared/maps}"
out="${OUT:-build/svm-report}"
seconds="${SECONDS_PER_RUN:-60}"
scenarios="${SCENARIOS:-5}"
iterations="${ITERATIONS:-1000}"
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(ranks overhead iterations)
mkdir -p "$out/runs"

source scripts/benchmark-rows.sh  # per map: medium agents and the highest count (the paper's evaluation counts)
selected() { [ -z "${MAPS:-}" ] || [[ " $MAPS " =~ " $1 " ]]; }

# solve <json> <map> <scenario> <agents> <flags...>: one run, its --out JSON kept (also when the
# run fails: the JSON then says why).
solve() {
  local json="$1" map="$2" scen="$3" agents="$4"
  shift 4
  [ -s "$json" ] && return 0  # already measured (delete $OUT/runs to measure again)
  "$lnslab" solve --map "$maps/$map.map" --scen "$maps/$map-random-$scen.scen" --agents "$agents" --seed 0 \
    --init lns2 "$@" --out "$json" >/dev/null 2>&1 || true
}

for part in "${parts[@]}"; do
  case "$part" in
    ranks)
      /usr/bin/python3 - "$out/ranks.md" maps/models <<'EOF'
import json, os, sys
out, folder = sys.argv[1], sys.argv[2]
paper = {"warehouse-10-20-10-2-1": (100, "5.9", "6.0"), "ost003d": (100, "6.2", "5.4"),
         "den520d": (200, "7.6", "7.0"), "Paris_1_256": (250, "7.7", "6.7")}
lines = ["| map | strategy | agents | candidates from | validation rank | of | best iteration | training time | paper reproduced / reported |",
         "|---|---|---|---|---|---|---|---|---|"]
for name in sorted(os.listdir(folder)):
    if not name.endswith(".json"): continue
    m = json.load(open(os.path.join(folder, name)))
    if m.get("format") != "lnslab-svm-model": continue  # the Neural-LNS sidecars beside them
    t = m["training"]
    strategy = "ori-svm" if m["setting"] == "ori" else "svm"
    source = "/".join(t["base_strategies"]) + (f" {t['min_size']}-{t['max_size']}" if t["min_size"] != t["max_size"] else f" {t['min_size']}")
    p = paper.get(t["map"])
    ref = f"{p[1]} / {p[2]} (at {p[0]})" if p and strategy == "ori-svm" else ""
    lines.append(f"| {t['map']} | {strategy} | {t['agents']} | {source} | {t['validation_rank']:.2f} | {t['candidates']} | "
                 f"{t['best_iteration']}/{t['iterations']} | {t['seconds'] / 60:.0f} min | {ref} |")
open(out, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
EOF
      ;;
    overhead)
      for row in "${benchmark_rows[@]}"; do
        read -r map medium _ _ _ highest <<<"$row"
        selected "$map" || continue
        for s in $(seq 1 "$scenarios"); do
          solve "$out/runs/overhead-$map-$highest-$s.json" "$map" "$s" "$highest" --strategy svm --time-limit "$seconds"
        done
      done
      /usr/bin/python3 - "$out" "$scenarios" <<'EOF'
import glob, json, sys
out, scenarios = sys.argv[1], int(sys.argv[2])
paper = {"empty-32-32": "0.4 / 41.4", "random-32-32-20": "3.2 / 38.2", "warehouse-10-20-10-2-1": "0.4 / 33.4",
         "ost003d": "1.9 / 33.5", "den520d": "1.7 / 45.0", "Paris_1_256": "1.5 / 35.1"}
lines = ["| map/agents | runs | proposition % | prediction % | replanning % | replans per iteration | paper Prop / Pred % |",
         "|---|---|---|---|---|---|---|"]
for map, ref in paper.items():
    runs = [json.load(open(f)) for f in sorted(glob.glob(f"{out}/runs/overhead-{map}-*.json"))]
    runs = [r for r in runs if r.get("overhead")]
    if not runs: continue
    share = lambda key: 100 * sum(r["overhead"][key] / r["core_time_s"] for r in runs) / len(runs)
    tries = sum(r["neighborhoods_tried"] / r["iterations"] for r in runs) / len(runs)
    lines.append(f"| {map}/{runs[0]['agents']} | {len(runs)} | {share('proposition_s'):.1f} | {share('prediction_s'):.1f} | "
                 f"{share('replan_s'):.1f} | {tries:.2f} | {ref} |")
open(f"{out}/overhead.md", "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
EOF
      ;;
    iterations)
      for row in "${benchmark_rows[@]}"; do
        read -r map medium _ _ _ highest <<<"$row"
        selected "$map" || continue
        base=$(/usr/bin/python3 -c 'import json,sys; t=json.load(open(sys.argv[1]))["training"]; print(t["base_strategies"][0], t["min_size"])' \
          "maps/models/$map-svm.json")
        read -r base_strategy base_size <<<"$base"
        init="$out/runs/iterations-$map-init.txt"
        [ -s "$init" ] || "$lnslab" solve --map "$maps/$map.map" --scen "$maps/$map-random-1.scen" --agents "$medium" --seed 0 \
          --init lns2 --time-limit 0 --paths "$init" >/dev/null
        svm_json="$out/runs/iterations-$map-svm.json"
        [ -s "$svm_json" ] || "$lnslab" solve --map "$maps/$map.map" --scen "$maps/$map-random-1.scen" --agents "$medium" \
          --seed 0 --init-paths "$init" --strategy svm --max-iterations "$iterations" --out "$svm_json" \
          --log "$out/runs/iterations-$map-svm.csv" >/dev/null
        replans=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["neighborhoods_tried"])' "$svm_json")
        base_json="$out/runs/iterations-$map-base.json"
        [ -s "$base_json" ] || "$lnslab" solve --map "$maps/$map.map" --scen "$maps/$map-random-1.scen" --agents "$medium" \
          --seed 0 --init-paths "$init" --strategy "$base_strategy" --neighborhood-size "$base_size" \
          --max-iterations "$replans" --out "$base_json" --log "$out/runs/iterations-$map-base.csv" >/dev/null
        /usr/bin/python3 - "$out" "$map" "$base_strategy/$base_size" <<'EOF'
import csv, json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out, map, base = sys.argv[1:4]
def curve(name):
    distances = json.load(open(f"{out}/runs/iterations-{map}-{name}.json"))["sum_of_distances"]
    replans, points = 0, []
    with open(f"{out}/runs/iterations-{map}-{name}.csv") as f:
        for row in csv.DictReader(f):
            if not points: points.append((0, int(row["old_sum_of_costs"]) - distances))
            replans += int(row["tries"])
            points.append((replans, int(row["new_sum_of_costs"]) - distances))
    return points
svm, rule = curve("svm"), curve("base")
with open(f"{out}/iterations-{map}.csv", "w") as f:
    f.write("strategy,replans,delay\n")
    for name, points in (("svm", svm), (base, rule)):
        for x, y in points: f.write(f"{name},{x},{y}\n")
plt.figure(figsize=(5, 3.5))
for name, points in (("svm", svm), (base, rule)):
    plt.plot([p[0] for p in points], [p[1] for p in points], label=name)
plt.xlabel("neighborhoods replanned"); plt.ylabel("delay"); plt.title(map); plt.legend(); plt.tight_layout()
plt.savefig(f"{out}/iterations-{map}.png", dpi=120)
line = f"{map}: delay {svm[0][1]} -> svm {svm[-1][1]}, {base} {rule[-1][1]} after {svm[-1][0]} neighborhoods replanned"
open(f"{out}/iterations.md", "a").write(f"- {line}\n")
print(line)
EOF
      done
      ;;
    *) echo "unknown part '$part' (ranks, overhead, iterations)" >&2; exit 2 ;;
  esac
done

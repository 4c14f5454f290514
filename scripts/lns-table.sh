#!/usr/bin/env bash
# Runs lnslab's LNS on random-1 of the six benchmark maps at the issue's agent counts and prints a
# markdown table of iterations per second and final delay. Runs are sequential (one core each).
#   scripts/lns-table.sh [seconds=60] [strategies="random-walk random-walk-prob adaptive"] [sizes="8 16"]
# Environment: LNSLAB_MAPS (default ../shared/maps), LNSLAB (default build/native/native/lnslab),
# EXTRA (more lnslab solve flags, e.g. "--init lacam2"), CASES (map/agent pairs to run, e.g.
# "den520d 700;Paris_1_256 550"; default the six below).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
strategies="${2:-random-walk random-walk-prob adaptive}"
sizes="${3:-8 16}"
maps="${LNSLAB_MAPS:-../shared/maps}"
lnslab="${LNSLAB:-build/native/native/lnslab}"
out="$(mktemp -d)"
echo "| map/agents | strategy | M | initial delay | final delay | iterations | iterations/s | AUC/1e4 |"
echo "|---|---|---|---|---|---|---|---|"
IFS=';' read -r -a cases <<< "${CASES:-random-32-32-20 250;warehouse-10-20-10-2-1 250;ost003d 400;den520d 700;Paris_1_256 550;empty-32-32 400}"
for case in "${cases[@]}"; do
  set -- $case
  for strategy in $strategies; do
    for m in $sizes; do
      json="$out/$1-$strategy-$m.json"
      if "$lnslab" solve --map "$maps/$1.map" --scen "$maps/$1-random-1.scen" --agents "$2" --seed 0 \
          --strategy "$strategy" --neighborhood-size "$m" --time-limit "$seconds" ${EXTRA:-} --out "$json" >/dev/null 2>&1 ||
         [ -s "$json" ]; then
        node -e '
          const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
          const [map, agents, strategy, m] = process.argv.slice(2);
          if (!j.initial.solved) { console.log(`| ${map}/${agents} | ${strategy} | ${m} | no initial solution | - | - | - | - |`); process.exit(0); }
          console.log(`| ${map}/${agents} | ${strategy} | ${m} | ${j.initial.delay} | ${j.final.delay} | ${j.iterations} | ${j.iterations_per_second.toFixed(1)} | ${j.auc_1e4.toFixed(2)} |`);
        ' "$json" "$1" "$2" "$strategy" "$m"
      else
        echo "| $1/$2 | $strategy | $m | run failed | - | - | - | - |"
      fi
    done
  done
done
rm -rf "$out"

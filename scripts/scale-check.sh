#!/usr/bin/env bash
# Peak RSS and time to the first LNS iteration on the issue-14 scale cases, for this build and for
# a previous revision built in a temporary worktree ("before"). Timed: run it on a quiet machine.
#   scripts/scale-check.sh [REV]    REV defaults to 0234485 (before the lazy distance tables)
# Cases: 1024x1024 random 10% / 2000 agents; 8192x8192 empty / 4 agents; and `gen scen` on the
# 1024x1024 map with 2000 agents. Time to the first iteration is the wall time of
# `solve --max-iterations 1` (load, initial solution, one iteration). The LNS iteration speed on
# den520d/900 (random-1, PP initial solution, 3000 iterations) shows lazy distances cost nothing
# once the search runs.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rev="${1:-0234485}"
after="$root/build/native/native/lnslab"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

before="$("$root/scripts/build-revision.sh" "$rev" "$work/before")"

"$after" gen map --type random --width 1024 --height 1024 --obstacles 10 --seed 1 --out "$work/r1024.map" >/dev/null
"$after" gen scen --map "$work/r1024.map" --agents 2000 --seed 1 --out "$work/r1024.scen" >/dev/null
"$after" gen map --type empty --width 8192 --height 8192 --out "$work/e8192.map" >/dev/null
"$after" gen scen --map "$work/e8192.map" --agents 4 --seed 1 --out "$work/e8192.scen" >/dev/null

# measure <label> <binary> args...: prints wall seconds, peak RSS and the initial line.
measure() {
  local label="$1" binary="$2"
  shift 2
  /usr/bin/time -f "%e %M" -o "$work/time" "$binary" "$@" >"$work/out" 2>&1 || true
  read -r seconds kb < <(tail -n 1 "$work/time")
  printf '%-34s %8.2f s %8.0f MiB  %s\n' "$label" "$seconds" "$((kb / 1024))" \
    "$(grep -m1 -E "^${LINE:-initial}|error" "$work/out" | cut -c1-90)"
}

for who in before after; do
  bin="$before"; [ "$who" = after ] && bin="$after"
  measure "$who: 1024^2 random-10%/2000" "$bin" solve --map "$work/r1024.map" --scen "$work/r1024.scen" --agents 2000 --max-iterations 1
  measure "$who: 8192^2 empty/4" "$bin" solve --map "$work/e8192.map" --scen "$work/e8192.scen" --agents 4 --max-iterations 1
  LINE=iterations measure "$who: den520d/900, 3000 iterations" "$bin" solve --map "${LNSLAB_MAPS:-$root/../shared/maps}/den520d.map" \
    --scen "${LNSLAB_MAPS:-$root/../shared/maps}/den520d-random-1.scen" --agents 900 --init pp --max-iterations 3000 --time-limit 600
  measure "$who: gen scen 1024^2/2000" "$bin" gen scen --map "$work/r1024.map" --agents 2000 --seed 1 --out "$work/$who.scen"
done
cmp -s "$work/before.scen" "$work/after.scen" && echo "gen scen: identical scenarios before and after"

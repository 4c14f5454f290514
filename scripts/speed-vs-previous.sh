#!/usr/bin/env bash
# LNS iterations per second of this build against a previous revision, on the six benchmark maps
# from one initial state, with identical solutions required. Timed: run it on a quiet machine.
#   scripts/speed-vs-previous.sh [REV] [ROUNDS]
# REV defaults to 69a7a72 (before the issue-15 SIPP and path-table work); it is built in a temporary
# worktree. Per map: random-1, seed 0, the LNS2 initial solution of this build written once and
# given to both (--init-paths), RandomWalk, M = 8, strict acceptance (as bench's baseline figures),
# a fixed number of iterations so both must reach the same solution_hash. The two binaries run
# alternately ROUNDS times (default 3); the table shows each one's median iterations per core
# second, their ratio, peak RSS, and whether the hashes agree.
# Environment: LNSLAB_MAPS (default ../shared/maps), SCALE (multiplies the iteration counts, default 1),
# CASES ("map agents iterations;..." to override the six below), BEFORE_BIN (an lnslab binary
# already built from REV, to skip building it again).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rev="${1:-69a7a72}"
rounds="${2:-3}"
maps="${LNSLAB_MAPS:-$root/../shared/maps}"
scale="${SCALE:-1}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

before="${BEFORE_BIN:-}"
if [ -z "$before" ]; then
  echo "building $rev and the current tree ..." >&2
  before="$("$root/scripts/build-revision.sh" "$rev" "$work/before")"
fi
[ -f "$root/build/native/CMakeCache.txt" ] ||
  cmake -S "$root" -B "$root/build/native" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build/native" --target lnslab >/dev/null
after="$root/build/native/native/lnslab"

# run <binary> <out.json> <time file> args...: one solve, its peak RSS in the time file.
run() {
  local binary="$1" json="$2" timing="$3"
  shift 3
  /usr/bin/time -f "%M" -o "$timing" "$binary" solve "$@" --out "$json" >/dev/null 2>&1
}
field() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
median() { tr ' ' '\n' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

echo "| map/agents | iterations | before it/s | after it/s | ratio | peak RSS before/after MiB | same solution |"
echo "|---|---|---|---|---|---|---|"
IFS=';' read -r -a cases <<< "${CASES:-empty-32-32 400 20000;random-32-32-20 250 20000;warehouse-10-20-10-2-1 250 15000;ost003d 400 2500;den520d 700 2500;Paris_1_256 550 5000}"
ratios=()
for case in "${cases[@]}"; do
  set -- $case
  map="$1" agents="$2" iterations=$(( $3 * scale ))
  instance=(--map "$maps/$map.map" --scen "$maps/$map-random-1.scen" --agents "$agents" --seed 0)
  "$after" solve "${instance[@]}" --time-limit 0 --paths "$work/init.paths" >/dev/null 2>&1
  common=("${instance[@]}" --init-paths "$work/init.paths" --strategy random-walk --neighborhood-size 8
          --accept strict --time-limit none --max-iterations "$iterations")
  speeds_before="" speeds_after="" rss_before=0 rss_after=0
  for ((r = 0; r < rounds; ++r)); do
    for who in before after; do
      bin="$before"; [ "$who" = after ] && bin="$after"
      run "$bin" "$work/$who.json" "$work/$who.time" "${common[@]}"
      speed="$(field "$work/$who.json" iterations_per_second)"
      kb="$(tail -n 1 "$work/$who.time")"
      if [ "$who" = before ]; then speeds_before+="$speed "; rss_before=$((kb / 1024)); else speeds_after+="$speed "; rss_after=$((kb / 1024)); fi
    done
  done
  b="$(echo $speeds_before | median)" a="$(echo $speeds_after | median)"
  ratio="$(python3 -c "print(f'{$a / $b:.2f}')")"
  ratios+=("$ratio")
  same=no
  [ "$(field "$work/before.json" solution_hash)" = "$(field "$work/after.json" solution_hash)" ] && same=yes
  printf '| %s/%s | %d | %.0f | %.0f | %s | %d / %d | %s |\n' "$map" "$agents" "$iterations" "$b" "$a" "$ratio" \
    "$rss_before" "$rss_after" "$same"
done
echo
echo "geometric mean ratio: $(python3 -c "import math,sys; r=[float(x) for x in sys.argv[1:]]; print(f'{math.exp(sum(map(math.log, r)) / len(r)):.2f}')" "${ratios[@]}")"

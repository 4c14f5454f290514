#!/usr/bin/env bash
# End-to-end checks of the `lnslab` command line: outputs, files written, error lines, exit codes.
#   tests/cli_test.sh <lnslab binary> <project maps folder> [sanitized|plain]
set -uo pipefail
lnslab="$1"
maps="$2"
build_kind="${3:-plain}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0

# expect <exit code> <stderr substring> -- command...
expect() {
  local code="$1" needle="$2"
  shift 3
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" -ne "$code" ]; then
    echo "FAIL: '$*' exited $got, expected $code"; cat "$work/err"; failures=$((failures + 1)); return
  fi
  if [ -n "$needle" ] && ! grep -qF -- "$needle" "$work/err"; then
    echo "FAIL: '$*' stderr lacks '$needle':"; cat "$work/err"; failures=$((failures + 1)); return
  fi
  if [ "$code" -eq 2 ] && [ "$(wc -l <"$work/err")" -ne 1 ]; then
    echo "FAIL: '$*' error is not one line:"; cat "$work/err"; failures=$((failures + 1))
  fi
}

map="$maps/lnslab-random-32-32-15.map"
scen="$maps/lnslab-random-32-32-15-1.scen"

# A good run writes its JSON and paths and reports validity.
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 50 --time-limit 0 --out "$work/r.json" --paths "$work/p.txt"
grep -q '"valid": true' "$work/r.json" || { echo "FAIL: result.json lacks valid=true"; failures=$((failures + 1)); }
grep -q '"sum_of_distances"' "$work/r.json" || { echo "FAIL: result.json lacks sum_of_distances"; failures=$((failures + 1)); }
[ "$(wc -l <"$work/p.txt")" -eq 50 ] || { echo "FAIL: paths file should have 50 lines"; failures=$((failures + 1)); }
grep -q '^Agent 0: ([0-9]*,[0-9]*)' "$work/p.txt" || { echo "FAIL: paths format"; failures=$((failures + 1)); }
grep -q '^valid  *yes' "$work/out" || { echo "FAIL: summary lacks 'valid yes'"; cat "$work/out"; failures=$((failures + 1)); }

# LNS: an iteration limit alone is exact and deterministic; the log has one row per iteration.
for run in a b; do
  expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 150 --seed 3 --strategy random-walk-prob \
    --max-iterations 200 --out "$work/$run.json" --log "$work/$run.csv"
done
[ "$(grep solution_hash "$work/a.json")" = "$(grep solution_hash "$work/b.json")" ] ||
  { echo "FAIL: same seed and iterations gave different solutions"; failures=$((failures + 1)); }
grep -q '"iterations": 200,' "$work/a.json" || { echo "FAIL: iteration limit not exact"; failures=$((failures + 1)); }
[ "$(wc -l <"$work/a.csv")" -eq 201 ] || { echo "FAIL: log should have 200 rows and a header"; failures=$((failures + 1)); }
head -1 "$work/a.csv" | grep -q '^iteration,core_time_s,wall_time_s,strategy,neighborhood_size,old_sum_of_costs,new_sum_of_costs,accepted,selection_us,replan_us,planner_expansions,prediction_us,tries$' ||
  { echo "FAIL: log header"; failures=$((failures + 1)); }
for key in '"final"' '"auc"' '"auc_1e4"' '"curve"' '"iterations_per_second"' '"core_time_s"' '"wall_time_s"' '"stop_reason": "iteration limit"'; do
  grep -q "$key" "$work/a.json" || { echo "FAIL: result.json lacks $key"; failures=$((failures + 1)); }
done
# The final delay in the JSON equals the last point of the curve.
node -e '
const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
if (j.final.delay !== j.curve[j.curve.length - 1].delay) throw new Error("curve end differs from final delay");
if (j.final.delay > j.initial.delay) throw new Error("delay grew");
if (j.valid !== true) throw new Error("not valid");
' "$work/a.json" || failures=$((failures + 1))
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 100 --time-limit 0.3 --clock wall --accept non-worsening \
  --strategy intersection --neighborhood-size 4 --out "$work/t.json"
grep -q '"stop_reason": "time limit"' "$work/t.json" || { echo "FAIL: wall time limit"; failures=$((failures + 1)); }

# LNS2, LaCAM2 and EECBS as initial solvers.
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 200 --init lns2 --max-iterations 20 --out "$work/n.json"
grep -q '"solver": "lns2"' "$work/n.json" || { echo "FAIL: lns2 not reported"; failures=$((failures + 1)); }
grep -q '"collision_curve"' "$work/n.json" || { echo "FAIL: lns2 collision curve missing"; failures=$((failures + 1)); }
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 200 --init lacam2 --max-iterations 20 --out "$work/l.json"
grep -q '"solver": "lacam2"' "$work/l.json" || { echo "FAIL: lacam2 not reported"; failures=$((failures + 1)); }
# EECBS as initial and as replan solver; a node budget it cannot meet is a clean failure (exit 1).
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 100 --init eecbs --replan eecbs --max-iterations 20 \
  --out "$work/e.json"
grep -q '"solver": "eecbs"' "$work/e.json" || { echo "FAIL: eecbs not reported"; failures=$((failures + 1)); }
expect 1 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 200 --init eecbs --eecbs-node-limit 1 --time-limit 0
grep -qF "eecbs failed after" "$work/out" && grep -qF "EECBS: high-level node limit (1) reached" "$work/out" ||
  { echo "FAIL: the EECBS node limit is not reported"; failures=$((failures + 1)); }

# A saved solution is a valid starting point; a wrong one is refused.
"$lnslab" solve --map "$map" --scen "$scen" --agents 150 --seed 3 --time-limit 0 --paths "$work/init.txt" >/dev/null
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 150 --init-paths "$work/init.txt" --max-iterations 50 \
  --out "$work/from.json"
grep -q '"solver": "file"' "$work/from.json" || { echo "FAIL: --init-paths not reported"; failures=$((failures + 1)); }
expect 2 "not a valid solution: solution has 150 paths for 149 agents" -- \
  "$lnslab" solve --map "$map" --scen "$scen" --agents 149 --init-paths "$work/init.txt"
expect 2 "paths line 1, column 1: expected 'Agent 0:'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --init-paths "$scen"

# Usage errors and bad files: one line on stderr, exit code 2.
expect 2 "--agents is required" -- "$lnslab" solve --map "$map" --scen "$scen"
expect 2 "cannot read '$work/missing.map'" -- "$lnslab" solve --map "$work/missing.map" --scen "$scen" --agents 5
expect 2 "it is a directory" -- "$lnslab" solve --map "$work" --scen "$scen" --agents 5
printf 'type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n' >"$work/bad.map"
expect 2 "map line 6: unknown cell 'x' at column 1" -- "$lnslab" solve --map "$work/bad.map" --scen "$scen" --agents 5
expect 2 "does not match the map's 16x16" -- "$lnslab" solve --map "$maps/lnslab-empty-16-16.map" --scen "$scen" --agents 5
expect 2 "the scenario has 200 agents, 201 requested" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 201
expect 2 "--agents" -- "$lnslab" solve --map "$map" --scen "$scen" --agents -3
expect 2 "--init" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --init cbs
expect 2 "--strategy must be one of random-walk, " -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --strategy no-such
expect 2 "--neighborhood-size must be a whole number in [1, 1000000000], got '0'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --neighborhood-size 0
expect 2 "--time-limit" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --time-limit -1
expect 2 "cannot write" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --log "$work/no/such/dir/log.csv"
expect 2 "cannot write" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --time-limit 0 --out "$work/no/such/dir/r.json"
expect 2 "A subcommand is required" -- "$lnslab"
expect 0 "" -- "$lnslab" --help

# Bad settings: non-finite and out-of-range numbers are refused, each message names its option.
expect 2 "--adaptive-reaction must be a number in [0, 1], got 'nan'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --strategy adaptive --adaptive-reaction nan
expect 2 "--adaptive-decay must be a number in [0, 1], got 'nan'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --strategy adaptive --adaptive-decay nan
expect 2 "--adaptive-reaction must be a number in [0, 1], got '2'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --adaptive-reaction 2
expect 2 "--init-time-limit must be a number in (0, 1000000000], got 'inf'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --init-time-limit inf
expect 2 "--init-time-limit must be a number in (0, 1000000000], got '1e308'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --init-time-limit 1e308
expect 2 "--time-limit must be a number in [0, 1000000000] or none, got 'inf'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --time-limit inf
expect 2 "--seed must be a whole number in [0, 9007199254740992], got '-1'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --seed -1
expect 2 "--max-iterations must be a whole number in [0, 9007199254740992] or none, got '9223372036854775808'" -- \
  "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --max-iterations 9223372036854775808

# Read errors are reported as such, not as malformed files.
expect 2 "cannot read '/proc/self/mem': Input/output error" -- "$lnslab" solve --map /proc/self/mem --scen "$scen" --agents 5

# A UTF-8 byte order mark (as editors write) is accepted in maps, scenarios and paths files.
printf '\xef\xbb\xbf' | cat - "$map" >"$work/bom.map"
printf '\xef\xbb\xbf' | cat - "$scen" >"$work/bom.scen"
"$lnslab" solve --map "$map" --scen "$scen" --agents 10 --time-limit 0 --paths "$work/ten.txt" >/dev/null
printf '\xef\xbb\xbf' | cat - "$work/ten.txt" >"$work/bom.txt"
expect 0 "" -- "$lnslab" solve --map "$work/bom.map" --scen "$work/bom.scen" --agents 10 --init-paths "$work/bom.txt" --max-iterations 5

# Messages that quote input escape control bytes (a scenario cell "\x1b[2J" must not clear the
# terminal), also in file names given on the command line.
sed '2s/^\([^\t]*\t[^\t]*\t[^\t]*\t[^\t]*\t\)[^\t]*/\1\x1b[2J/' "$scen" >"$work/esc.scen"
expect 2 "scenario line 2: start x is not an integer: '\\x1b[2J'" -- "$lnslab" solve --map "$map" --scen "$work/esc.scen" --agents 5
grep -q $'\x1b' "$work/err" && { echo "FAIL: an escape byte reached stderr"; failures=$((failures + 1)); }
expect 2 "cannot read '$work/\\x1b[2J.map'" -- "$lnslab" solve --map "$work/"$'\x1b[2J'.map --scen "$scen" --agents 5
grep -q $'\x1b' "$work/err" && { echo "FAIL: an escape byte from a file name reached stderr"; failures=$((failures + 1)); }

# The paths parser is strict: junk around coordinates or a missing '->' is refused with its column.
printf 'Agent 0: hello (0,1) world (0,2)\n' >"$work/junk.txt"
expect 2 "paths line 1, column 10: expected '(' to start a coordinate, found 'hello (0,1) world (0,2)'" -- \
  "$lnslab" solve --map "$map" --scen "$scen" --agents 1 --init-paths "$work/junk.txt"
printf 'Agent 0: (0,1) (0,2)\n' >"$work/noarrow.txt"
expect 2 "paths line 1, column 16: expected '->' or the end of the line, found '(0,2)'" -- \
  "$lnslab" solve --map "$map" --scen "$scen" --agents 1 --init-paths "$work/noarrow.txt"

# --out always has the documented keys, also when the LNS runs no iteration (time limit 0,
# iteration limit 0, an optimal initial solution): zeros and the initial point of the curve.
printf 'type octile\nheight 1\nwidth 3\nmap\n...\n' >"$work/line.map"
printf 'version 1\n0\tline.map\t3\t1\t0\t0\t2\t0\t2\n' >"$work/line.scen"
for case in "time0:$map:$scen:50:--time-limit 0" "iter0:$map:$scen:50:--max-iterations 0" "optimal:$work/line.map:$work/line.scen:1:"; do
  IFS=: read -r name m s k extra <<<"$case"
  # shellcheck disable=SC2086
  expect 0 "" -- "$lnslab" solve --map "$m" --scen "$s" --agents "$k" $extra --out "$work/$name.json"
  node -e '
const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
const keys = ["map", "scen", "agents", "seed", "sum_of_distances", "initial", "lns", "final", "iterations",
  "accepted_iterations", "failed_selections", "iterations_per_second", "auc", "auc_1e4", "core_time_s",
  "wall_time_s", "curve", "arms", "valid", "solution_hash"];
for (const k of keys) if (!(k in j)) throw new Error(`${process.argv[2]}: no key ${k}`);
if (j.iterations !== 0 || j.auc !== 0 || j.curve.length !== 1 || j.curve[0].delay !== j.initial.delay)
  throw new Error(`${process.argv[2]}: expected no iteration and the initial point only`);
if (typeof j.lns.stop_reason !== "string") throw new Error(`${process.argv[2]}: no stop reason`);
' "$work/$name.json" "$name" || failures=$((failures + 1))
done
grep -q '"stop_reason": "optimal"' "$work/optimal.json" || { echo "FAIL: optimal stop reason"; failures=$((failures + 1)); }

# --clock wall: the AUC runs over wall time up to the time limit, so it is at least the final
# delay times the limit (the delay never falls below it).
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 150 --time-limit 0.3 --clock wall --out "$work/wall.json"
node -e '
const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
if (j.lns.stop_reason !== "time limit") throw new Error("wall run not stopped by its time limit");
if (!(j.auc >= j.final.delay * 0.3 - 1e-9)) throw new Error(`AUC ${j.auc} cut before the wall limit (final delay ${j.final.delay})`);
' "$work/wall.json" || failures=$((failures + 1))

# Out of memory ends with a clear message and exit code 1, not an abort (not under sanitizers,
# which reserve more address space than the limit allows). The limit leaves room for lnslab and
# its shared libraries (LibTorch is a plugin, not loaded here) but not for a 2048^2 instance,
# which takes about 300 MB.
if [ "$build_kind" != sanitized ]; then
  "$lnslab" gen map --type empty --width 2048 --height 2048 --out "$work/big.map" >/dev/null
  printf 'version 1\n0\tbig.map\t2048\t2048\t0\t0\t2047\t2047\t4094\n' >"$work/big.scen"
  expect 1 "lnslab: error: out of memory while" -- \
    bash -c 'ulimit -v 200000 && exec "$@"' _ "$lnslab" solve --map "$work/big.map" --scen "$work/big.scen" --agents 1
fi

# Generators write files the solver accepts.
expect 0 "" -- "$lnslab" gen map --type warehouse --shelf-rows 3 --shelf-columns 3 --out "$work/w.map"
expect 0 "" -- "$lnslab" gen scen --map "$work/w.map" --agents 20 --seed 4 --out "$work/w.scen"
expect 0 "" -- "$lnslab" solve --map "$work/w.map" --scen "$work/w.scen" --agents 20 --time-limit 0.2
expect 2 "obstacle percentage must be in [0, 100)" -- "$lnslab" gen map --type random --obstacles 120 --out "$work/x.map"
expect 2 "cannot place 500 agents" -- "$lnslab" gen scen --map "$maps/lnslab-empty-16-16.map" --agents 500 --out "$work/x.scen"

# SVM-LNS: a tiny model trained on generated scenes, used by --strategy svm, refused where it
# does not fit; learned strategies report their overheads.
expect 0 "" -- "$lnslab" train svm --map "$map" --agents 40 --size 6 --scenes 2 --validation-scenes 1 --iterations 3 \
  --out "$work/m.json" --log "$work/m.csv"
grep -q '"format": "lnslab-svm-model"' "$work/m.json" || { echo "FAIL: no model written"; failures=$((failures + 1)); }
[ "$(wc -l <"$work/m.csv")" -eq 4 ] || { echo "FAIL: training log should have 3 rows and a header"; failures=$((failures + 1)); }
grep -q '^iteration   3/3: validation rank' "$work/out" || { echo "FAIL: training progress lines"; cat "$work/out"; failures=$((failures + 1)); }
for run in a b; do
  expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 100 --seed 2 --strategy svm --model "$work/m.json" \
    --max-iterations 40 --out "$work/svm-$run.json"
done
[ "$(grep solution_hash "$work/svm-a.json")" = "$(grep solution_hash "$work/svm-b.json")" ] ||
  { echo "FAIL: svm: same seed and iterations gave different solutions"; failures=$((failures + 1)); }
grep -q '^overhead  *proposition [0-9.]* %, prediction [0-9.]* % of core time' "$work/out" ||
  { echo "FAIL: svm summary lacks the overhead line"; cat "$work/out"; failures=$((failures + 1)); }
node -e '
const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
const o = j.overhead;
if (!(o.proposition_s > 0 && o.prediction_s > 0 && o.replan_s > 0)) throw new Error("overhead " + JSON.stringify(o));
if (Math.abs(o.proposition_s + o.prediction_s + o.replan_s - j.core_time_s) > 1e-6) throw new Error("overhead does not add up");
if (!(j.neighborhoods_tried >= j.iterations)) throw new Error("neighborhoods_tried " + j.neighborhoods_tried);
if (j.lns.options.model !== process.argv[2]) throw new Error("model option " + j.lns.options.model);
if (j.valid !== true) throw new Error("not valid");
' "$work/svm-a.json" "$work/m.json" || failures=$((failures + 1))
expect 2 "$work/m.json: the model was trained on map 'lnslab-random-32-32-15' (32x32), not on this 16x16 map" -- \
  "$lnslab" solve --map "$maps/lnslab-empty-16-16.map" --scen "$maps/lnslab-empty-16-16-1.scen" --agents 20 --strategy svm --model "$work/m.json"
expect 2 "$work/m.json: it was trained in the \"unified\" setting, for --strategy svm, not ori-svm" -- \
  "$lnslab" solve --map "$map" --scen "$scen" --agents 20 --strategy ori-svm --model "$work/m.json"
expect 2 "--strategy svm needs a trained model: give --model F (there is no " -- \
  "$lnslab" solve --map "$map" --scen "$scen" --agents 20 --strategy svm
expect 2 "--model: cannot read '$work/none.json'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 20 --strategy svm --model "$work/none.json"
printf '{"format": "lnslab-svm-model", "version": 1,\n "setting": }\n' >"$work/bad.json"
expect 2 "$work/bad.json: not JSON: line 2, column 13: expected a JSON value" -- \
  "$lnslab" solve --map "$map" --scen "$scen" --agents 20 --strategy svm --model "$work/bad.json"
expect 2 "unknown strategy 'greedy'" -- "$lnslab" train svm --map "$map" --agents 20 --base greedy --out "$work/x.json"

# The contextual bandit's prior: saved at the end of a run, read back by a later one, the
# map and command recorded; refused on another map, and for strategies that keep nothing.
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 100 --strategy contextual --max-iterations 200 \
  --contextual-memory 1 --save-learned "$work/prior.json"
node -e '
const j = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
if (j.format !== "lnslab-contextual-prior" || j.map !== "lnslab-random-32-32-15" || j.arms.length !== 9) throw new Error(JSON.stringify(j).slice(0, 200));
if (!j.command.includes("--save-learned")) throw new Error("command " + j.command);
if (Math.round(j.arms.reduce((n, a) => n + a.pulls, 0)) !== 200) throw new Error("pulls do not add up to the iterations");
' "$work/prior.json" || failures=$((failures + 1))
for run in a b; do
  expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 100 --seed 3 --strategy contextual --model "$work/prior.json" \
    --max-iterations 100 --out "$work/prior-$run.json"
done
[ "$(grep solution_hash "$work/prior-a.json")" = "$(grep solution_hash "$work/prior-b.json")" ] ||
  { echo "FAIL: contextual prior: same seed and iterations gave different solutions"; failures=$((failures + 1)); }
expect 2 "$work/prior.json: the model was trained on map 'lnslab-random-32-32-15' (32x32), not on this 16x16 map" -- \
  "$lnslab" solve --map "$maps/lnslab-empty-16-16.map" --scen "$maps/lnslab-empty-16-16-1.scen" --agents 20 --strategy contextual \
  --model "$work/prior.json"
expect 2 "--save-learned: --strategy random-walk keeps nothing it learns" -- \
  "$lnslab" solve --map "$map" --scen "$scen" --agents 20 --strategy random-walk --save-learned "$work/x.json"

if [ "$failures" -ne 0 ]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"

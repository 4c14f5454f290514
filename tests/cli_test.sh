#!/usr/bin/env bash
# End-to-end checks of the `lnslab` command line: outputs, files written, error lines, exit codes.
#   tests/cli_test.sh <lnslab binary> <project maps folder>
set -uo pipefail
lnslab="$1"
maps="$2"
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

# LNS2 and LaCAM2 as initial solvers.
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 200 --init lns2 --max-iterations 20 --out "$work/n.json"
grep -q '"solver": "lns2"' "$work/n.json" || { echo "FAIL: lns2 not reported"; failures=$((failures + 1)); }
grep -q '"collision_curve"' "$work/n.json" || { echo "FAIL: lns2 collision curve missing"; failures=$((failures + 1)); }
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 200 --init lacam2 --max-iterations 20 --out "$work/l.json"
grep -q '"solver": "lacam2"' "$work/l.json" || { echo "FAIL: lacam2 not reported"; failures=$((failures + 1)); }

# A saved solution is a valid starting point; a wrong one is refused.
"$lnslab" solve --map "$map" --scen "$scen" --agents 150 --seed 3 --time-limit 0 --paths "$work/init.txt" >/dev/null
expect 0 "" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 150 --init-paths "$work/init.txt" --max-iterations 50 \
  --out "$work/from.json"
grep -q '"solver": "file"' "$work/from.json" || { echo "FAIL: --init-paths not reported"; failures=$((failures + 1)); }
expect 2 "not a valid solution: solution has 150 paths for 149 agents" -- \
  "$lnslab" solve --map "$map" --scen "$scen" --agents 149 --init-paths "$work/init.txt"
expect 2 "paths line 1: expected 'Agent 0:'" -- "$lnslab" solve --map "$map" --scen "$scen" --agents 5 --init-paths "$scen"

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

if [ "$failures" -ne 0 ]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"

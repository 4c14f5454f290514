#!/usr/bin/env bash
# lnslab eval on a real Slurm: starts a single-node Slurm (scripts/slurm-local.sh), submits the
# tiny plan (6 LNS cells with an iteration limit, so deterministic) in tasks of 2 cells, waits,
# collects, and checks every cell's solution hash, final delay and iterations against a local
# --jobs 2 run of the same plan. Stops the daemons it started. Skipped (exit 77) when not root or
# Slurm cannot be installed.
#   tests/slurm_test.sh <lnslab binary> <source folder> <sanitized build: ON|OFF>
set -uo pipefail
lnslab="$1"
source_dir="$2"
sanitized="${3:-OFF}"
plan="$source_dir/bench/plans/tiny.json"

skip() { echo "SKIPPED: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root to run slurmctld, slurmd and munged (run as root, e.g. in CI)"
if ! command -v sbatch >/dev/null || ! command -v slurmd >/dev/null || ! command -v munged >/dev/null; then
  "$source_dir/scripts/install-deps.sh" slurm >/dev/null 2>&1 || skip "slurm-wlm and munge are not installed and could not be installed"
fi

work="$(mktemp -d)"
chmod 755 "$work"  # munged runs as user munge and keeps its socket below
export LNSLAB_SLURM_DIR="$work/slurm-daemons"
# One local Slurm at a time on this machine (e.g. the Release and the sanitizer build's tests).
exec 9>/tmp/lnslab-slurm-test.lock
flock -w 900 9 || { echo "FAIL: another Slurm test held the lock for 15 minutes"; exit 1; }
cleanup() {
  "$source_dir/scripts/slurm-local.sh" stop
  rm -rf "$work"
}
trap cleanup EXIT

cap=()
[ "$sanitized" = ON ] && cap=(--memory-cap 0)  # sanitizer binaries cannot run under an address-space cap

conf="$("$source_dir/scripts/slurm-local.sh" start)" && [ -n "$conf" ] ||
  { echo "FAIL: could not start Slurm; logs:"; tail -n 20 "$LNSLAB_SLURM_DIR"/*.log "$LNSLAB_SLURM_DIR"/munge/*.log; exit 1; }
eval "$conf"

"$lnslab" eval "$plan" --run-dir "$work/local" --jobs 2 "${cap[@]}" >"$work/local.log" 2>&1 ||
  { echo "FAIL: local run"; cat "$work/local.log"; exit 1; }
"$lnslab" eval "$plan" --run-dir "$work/slurm" --slurm --chunk 2 "${cap[@]}" >"$work/submit.log" 2>&1 ||
  { echo "FAIL: submission"; cat "$work/submit.log"; exit 1; }
cat "$work/submit.log"
grep -q "6 LNS cells in 3 tasks" "$work/submit.log" || { echo "FAIL: expected 3 tasks of 2 cells"; exit 1; }

for _ in $(seq 300); do
  [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 1
done
[ -z "$(squeue -h)" ] || { echo "FAIL: jobs still queued after 5 minutes"; squeue; exit 1; }

"$lnslab" eval "$plan" --run-dir "$work/slurm" --status "${cap[@]}" | tee "$work/status.log"
grep -q "6/6 results written" "$work/status.log" || { echo "FAIL: status does not count 6 results"; cat "$work"/slurm/slurm/1/*.out; exit 1; }
grep -q "sacct" "$work/status.log" || { echo "FAIL: status says nothing about sacct"; exit 1; }
"$lnslab" eval "$plan" --run-dir "$work/slurm" --collect "${cap[@]}" || { echo "FAIL: collect"; exit 1; }

rows() {
  /usr/bin/python3 - "$1" <<'EOF'
import json, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
for key, status, attempts, result in db.execute("SELECT key, status, attempts, result FROM cells ORDER BY key"):
    r = json.loads(result) if result else {}
    print(key, status, attempts, r.get("solution_hash"), r.get("final", {}).get("delay"), r.get("iterations"))
EOF
}
rows "$work/local/results.sqlite" >"$work/local.rows"
rows "$work/slurm/results.sqlite" >"$work/slurm.rows"
cat "$work/slurm.rows"
[ "$(grep -c ' done 1 ' "$work/slurm.rows")" -eq 8 ] || { echo "FAIL: expected 8 done rows (2 initial states, 6 cells)"; exit 1; }
diff "$work/local.rows" "$work/slurm.rows" || { echo "FAIL: Slurm results differ from the local run"; exit 1; }
echo "OK: Slurm results equal the local run's"

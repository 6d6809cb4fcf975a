#!/usr/bin/env bash
# stress_test.sh N: runs the whole suite (launch_scripts/test.sh) N times in a row while a CPU hog
# keeps every core busy (one busy loop per core, at normal priority; killed on exit), and prints
# each run's "N passed, N failed" line and the names of the failed tests (from the JUnit results,
# launch_scripts/count_results.py). Extra time for slow machines: DTPP_TEST_TIME_SCALE (see
# README, "Tests"). Exit status: 0 when every run passed, 1 otherwise, 2 for a bad argument.
set -uo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
runs=${1:-}
if ! [[ "$runs" =~ ^[1-9][0-9]*$ ]]; then
  echo "usage: $0 N   (N >= 1: how many times to run the whole suite under load)" >&2
  exit 2
fi

hogs=()
stop_hogs() {
  for pid in "${hogs[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${hogs[@]}"; do wait "$pid" 2>/dev/null; done
  hogs=()
}
trap stop_hogs EXIT
trap 'exit 130' INT TERM
cores=$(nproc)
for ((c = 0; c < cores; ++c)); do
  bash -c 'while :; do :; done' &
  hogs+=($!)
done
echo "stress_test: $cores busy loop(s) running (pids ${hogs[*]}), $runs run(s) of test.sh"

logdir=$(mktemp -d /tmp/dtpp_stress.XXXXXX)
passed_runs=0
for ((r = 1; r <= runs; ++r)); do
  log="$logdir/run_$r.log"
  start=$(date +%s)
  "$repo/launch_scripts/test.sh" >"$log" 2>&1
  status=$?
  summary=$(grep -E '^[0-9]+ passed, [0-9]+ failed' "$log" | tail -n 1)
  echo "run $r/$runs ($(($(date +%s) - start)) s): ${summary:-no result line (see $log)}"
  grep '^FAILED: ' "$log" | sed 's/^/  /'
  [ "$status" -eq 0 ] && passed_runs=$((passed_runs + 1))
done
echo "stress_test: $passed_runs of $runs run(s) passed (logs in $logdir)"
[ "$passed_runs" -eq "$runs" ]

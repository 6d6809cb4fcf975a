#!/usr/bin/env bash
# Installs what is missing, builds, runs every gtest and rostest through `catkin_make run_tests`
# inside a private network namespace (LCM multicast and ROS never leave the machine), and ends
# with one line "N passed, N failed" counted from the JUnit results. Exits non-zero on failure.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ws=$("$repo/launch_scripts/build.sh" | tail -n 1)
export PATH=/usr/bin:$PATH
results="$ws/build/test_results"
rm -rf "$results"

# -k: one test's broken runner (catkin's run_tests.py failing, not a test failing) must not stop
# the others; such a break is counted as a failure below instead of passing silently.
run_tests='source "'"$ws"'/devel/setup.bash" && cd "'"$ws"'" && catkin_make run_tests -j1 -k'
rc=0
if [ "$(id -u)" -eq 0 ] && command -v unshare >/dev/null; then
  "$repo/launch_scripts/netns_run.sh" bash -c "$run_tests" || rc=$?
else
  echo "test.sh: not root, running tests without a private network namespace" >&2
  bash -c "$run_tests" || rc=$?
fi
if [ "$rc" -ne 0 ]; then
  # catkin's run_tests targets exit 0 when tests fail (the JUnit files say so): a non-zero status
  # means a test could not be run or its result not be read. Count it as a failed test.
  mkdir -p "$results/dtpp"
  printf '<?xml version="1.0"?>\n<testsuite name="run_tests" tests="1" failures="1" errors="0"><testcase classname="test.sh" name="run_tests"><failure message="catkin_make run_tests exited %s: a test runner failed (see the log above)"/></testcase></testsuite>\n' "$rc" > "$results/dtpp/test_sh-run_tests.xml"
fi

/usr/bin/python3 "$repo/launch_scripts/count_results.py" "$results"

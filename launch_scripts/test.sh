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

run_tests='source "'"$ws"'/devel/setup.bash" && cd "'"$ws"'" && catkin_make run_tests -j1'
if [ "$(id -u)" -eq 0 ] && command -v unshare >/dev/null; then
  "$repo/launch_scripts/netns_run.sh" bash -c "$run_tests" || true
else
  echo "test.sh: not root, running tests without a private network namespace" >&2
  bash -c "$run_tests" || true
fi

/usr/bin/python3 "$repo/launch_scripts/count_results.py" "$results"

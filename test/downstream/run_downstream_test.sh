#!/usr/bin/env bash
# Builds test/downstream/dtpp_downstream_check, a catkin package that does
# find_package(catkin REQUIRED COMPONENTS dtpp) and links dtpp_model, against dtpp's devel space
# and then against its install space (`cmake --install` of the dtpp build into <ws>/install, the
# prefix `catkin_make install` uses), each in a fresh catkin workspace and a clean environment,
# and checks that its policy synthesis prints exactly the values dtpp_policy prints.
# Usage: test/downstream/run_downstream_test.sh WS   (WS: the dtpp workspace build.sh made)
set -euo pipefail
ws=$(cd "$1" && pwd)
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export PATH=/usr/bin:$PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scenario_name=scenarios/two_robot_one_task.yaml

# The reference: dtpp's own tool on the same scenario, as "task agent reach cost" lines.
"$ws/devel/lib/dtpp/dtpp_policy" --scenario "$here/../../$scenario_name" --json |
  /usr/bin/python3 -c 'import json, sys
for v in json.load(sys.stdin)["values"]:
    print("%d %d %.6f %.6f" % (v["task"], v["agent"], v["reach_probability"], v["expected_cost"]))' \
  > "$tmp/expected.txt"
[ -s "$tmp/expected.txt" ] || { echo "dtpp_policy printed no values" >&2; exit 1; }

# build_against SPACE: a fresh workspace with the downstream package, built and run with only
# SPACE/setup.bash sourced (no variable of the calling environment leaks in).
build_against() {
  local space=$1 dws=$tmp/ws_$(basename "$1")
  mkdir -p "$dws/src"
  cp -r "$here/dtpp_downstream_check" "$dws/src/"
  local got=$tmp/got_$(basename "$space").txt
  if ! env -i HOME="$HOME" PATH=/usr/bin:/bin bash -c "
    set -e
    source '$space/setup.bash'
    cd '$dws'
    catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 > build.log 2>&1 || { tail -n 40 build.log; exit 1; }
    source devel/setup.bash
    \"\$(catkin_find --first-only dtpp_downstream_check synthesize_policies)\" \
      \"\$(rospack find dtpp)/$scenario_name\"" > "$got"; then
    echo "downstream against $space: build or run failed:" >&2
    cat "$got" >&2
    return 1
  fi
  if ! diff -u "$tmp/expected.txt" "$got"; then
    echo "downstream against $space: values differ from dtpp_policy" >&2
    return 1
  fi
  echo "ok: downstream package built against $space, $(wc -l < "$tmp/expected.txt") values equal dtpp_policy's"
}

build_against "$ws/devel"
cmake --install "$ws/build" > "$tmp/install.log" 2>&1 || { tail -n 40 "$tmp/install.log"; exit 1; }
build_against "$ws/install"

#!/usr/bin/env bash
# Builds dtpp in a catkin workspace outside this repository (launch_scripts/workspace.sh says
# where: DTPP_WS, the enclosing <ws>/src checkout, or ~/.cache/dtpp/ws-<name>-<hash>), whose
# src/dtpp links to the repository. Installs missing dependencies first. Prints the workspace
# path on the last line; `source <ws>/devel/setup.bash` then finds dtpp by name.
#   DTPP_WS=DIR         workspace location (never inside the repository)
#   DTPP_BUILD_TYPE=T   CMake build type (default: RelWithDebInfo, asserts kept)
#   DTPP_SANITIZE=1     build with ASan/UBSan (use a separate DTPP_WS)
#   DTPP_TARGETS="T..." build only these make targets (e.g. "dtpp_run planner_node"), no tests
#   DTPP_TESTS=0        build everything but the test binaries (`catkin_make tests` skipped)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)
"$repo/launch_scripts/install_deps.sh" >&2
export PATH=/usr/bin:$PATH   # catkin and rostest need Debian's python3 with the ROS modules
ws=$("$repo/launch_scripts/workspace.sh")

# Workspaces of older versions sat in build/ws with src/dtpp linking back here: the loop that
# breaks roslaunch and rosrun. Unlink it (only the link; the old build stays, unused).
old_link="$repo/build/ws/src/dtpp"
if [ -L "$old_link" ] && [ "$(realpath "$old_link")" = "$repo" ]; then
  rm "$old_link"
  echo "build.sh: removed the old in-tree workspace link $old_link (delete $repo/build/ws at will)" >&2
fi

mkdir -p "$ws/src"
if [ "$(realpath -m "$ws/src/$(basename "$repo")")" != "$repo" ]; then
  # Not checked out inside the workspace: link it in as src/dtpp.
  if [ -e "$ws/src/dtpp" ] && [ ! -L "$ws/src/dtpp" ]; then
    echo "build.sh: $ws/src/dtpp exists and is not a link; choose another DTPP_WS" >&2
    exit 2
  fi
  ln -sfn "$repo" "$ws/src/dtpp"
fi
cd "$ws"
sanitize=OFF
[ "${DTPP_SANITIZE:-0}" = "1" ] && sanitize=ON
read -r -a targets <<< "${DTPP_TARGETS:-}"
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE="${DTPP_BUILD_TYPE:-RelWithDebInfo}" \
  -DCATKIN_ENABLE_TESTING=ON -DDTPP_SANITIZE=$sanitize -j"$(nproc)" "${targets[@]}" >&2
if [ ${#targets[@]} -eq 0 ] && [ "${DTPP_TESTS:-1}" != 0 ]; then
  catkin_make tests -j"$(nproc)" >&2
fi
echo "$ws"

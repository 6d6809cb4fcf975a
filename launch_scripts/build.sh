#!/usr/bin/env bash
# Builds dtpp in a catkin workspace under build/ (the workspace's src/dtpp links to this
# repository). Installs missing dependencies first. Prints the workspace path on the last line.
#   DTPP_WS=DIR         workspace location (default: <repo>/build/ws)
#   DTPP_BUILD_TYPE=T   CMake build type (default: RelWithDebInfo, asserts kept)
#   DTPP_SANITIZE=1     build with ASan/UBSan (use a separate DTPP_WS)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$repo/launch_scripts/install_deps.sh" >&2
export PATH=/usr/bin:$PATH   # catkin and rostest need Debian's python3 with the ROS modules
ws=${DTPP_WS:-$repo/build/ws}
mkdir -p "$ws/src"
ln -sfn "$repo" "$ws/src/dtpp"
cd "$ws"
sanitize=OFF
[ "${DTPP_SANITIZE:-0}" = "1" ] && sanitize=ON
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE="${DTPP_BUILD_TYPE:-RelWithDebInfo}" \
  -DCATKIN_ENABLE_TESTING=ON -DDTPP_SANITIZE=$sanitize -j"$(nproc)" >&2
catkin_make tests -j"$(nproc)" >&2
echo "$ws"

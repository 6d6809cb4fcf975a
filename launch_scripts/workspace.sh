#!/usr/bin/env bash
# Prints the catkin workspace that build.sh builds this repository in (demo.sh and test.sh use
# the same one). The workspace is never inside the repository: roslaunch, rosrun and rospack walk
# the package directory (following links), and a workspace under it, whose src/dtpp links back
# to the package, is a loop ("multiple files named [X.launch]", "File system loop detected").
#   1. DTPP_WS if set (refused if it lies inside the repository);
#   2. the enclosing workspace if the repository is checked out as <ws>/src/<dir> of a catkin
#      workspace (<ws>/.catkin_workspace exists), the usual ROS layout;
#   3. otherwise ${XDG_CACHE_HOME:-~/.cache}/dtpp/ws-<name>-<hash of the repository path>, one
#      per clone (${TMPDIR:-/tmp}/dtpp-<uid>/... if there is no writable home).
# Usage: launch_scripts/workspace.sh   (exit 2 with a message for a DTPP_WS inside the repository)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)

if [ -n "${DTPP_WS:-}" ]; then
  ws=$(realpath -m "$DTPP_WS")
  case "$ws/" in
    "$repo/"*)
      echo "workspace.sh: DTPP_WS=$DTPP_WS lies inside the repository $repo; roslaunch and rosrun" \
        "would crawl it in a loop. Choose a directory outside it." >&2
      exit 2
      ;;
  esac
  echo "$ws"
  exit 0
fi

parent=$(dirname "$repo")
if [ "$(basename "$parent")" = src ] && [ -f "$(dirname "$parent")/.catkin_workspace" ]; then
  dirname "$parent"
  exit 0
fi

base=${XDG_CACHE_HOME:-${HOME:-/nonexistent}/.cache}/dtpp
if ! mkdir -p "$base" 2>/dev/null || [ ! -w "$base" ]; then
  base=${TMPDIR:-/tmp}/dtpp-$(id -u)
fi
hash=$(printf '%s' "$repo" | sha1sum | cut -c1-8)
echo "$base/ws-$(basename "$repo")-$hash"

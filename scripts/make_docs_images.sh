#!/usr/bin/env bash
# Regenerates the README pictures in docs/images/ with dtpp's own commands: dtpp_run plays each
# paper scenario (fixed seed), dtpp_render draws a contact sheet of several steps of its trace.
#   scripts/make_docs_images.sh [BIN_DIR]
# BIN_DIR holds dtpp_run and dtpp_render (default: $DTPP_BIN, else the workspace of
# launch_scripts/build.sh: $(launch_scripts/workspace.sh)/devel/lib/dtpp). Needs no display.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${1:-${DTPP_BIN:-$("$repo/launch_scripts/workspace.sh")/devel/lib/dtpp}}
for exe in dtpp_run dtpp_render; do
  if [ ! -x "$bin/$exe" ]; then
    echo "make_docs_images: $bin/$exe not found; build first (launch_scripts/build.sh) or pass BIN_DIR" >&2
    exit 2
  fi
done
out="$repo/docs/images"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

# scenario  steps-to-run  seed  frames  extra dtpp_render options
render() {
  local name=$1 steps=$2 seed=$3 frames=$4
  shift 4
  local steps_opt=()
  [ "$steps" != "-" ] && steps_opt=(--steps "$steps")
  "$bin/dtpp_run" --scenario "$repo/scenarios/$name.yaml" --seed "$seed" "${steps_opt[@]}" \
    --trace "$work/$name.jsonl" --quiet
  "$bin/dtpp_render" --scenario "$repo/scenarios/$name.yaml" --trace "$work/$name.jsonl" \
    --sheet "$frames" --columns 2 --width 720 --height 420 "$@" -o "$out/$name.png" >/dev/null
  echo "$out/$name.png"
}

# Table I / Fig. 2: both robots commit at t = 0; at t = 1 robot 1 has seen the uncertain cell free
# and robot 2 is released; robot 1 crosses and arrives.
render two_robot_one_task - 1 0,1,3,5
# The turtlebot experiment (Fig. 4): generated tasks; by t = 2 the robots have seen one shortcut
# blocked ([1, 1], opaque) and one free ([2, 3], outline only).
render turtlebot_experiment 20 1 1,2,6,16 --pitch 70
# Task emergence with three Segways (Fig. 6): task 2 appears, robot 2 sees [1, 2] blocked and
# switches, local resolution at the goal, two arrivals.
render segway_task_emergence - 1 0,2,5,8 --pitch 68

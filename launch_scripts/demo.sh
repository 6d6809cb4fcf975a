#!/usr/bin/env bash
# Main job: installs what is missing, builds, runs the paper's turtlebot experiment and writes
# its trace, summary and plots under one output folder, whose path is the last line printed.
#
#   launch_scripts/demo.sh [--mode offline|ros|physics] [--out DIR] [--seed S] [--steps N] [--scenario FILE]
#                          [--no-build]
#
#   --mode offline   (default) the ROS-free closed loop (dtpp_run); the fast path
#   --mode ros       also the full node graph: a planner_node per robot over LCM and the kinematic
#                    simulator, in a private network namespace (records planner_<id>.jsonl)
#   --mode physics   the same with the ODE physics simulator (sim time, as fast as it can)
#   --out DIR        output folder (default: out/demo-<timestamp> under the current directory)
#   --seed S         world and task-generator seed (default 1)
#   --steps N        steps to run (default 100)
#   --scenario FILE  scenario file (default scenarios/turtlebot_experiment.yaml)
#   --no-build       use the already built workspace (launch_scripts/workspace.sh) as it is
#
# The build makes only what the chosen mode runs (no tests, no benchmarks): build.sh with
# DTPP_TARGETS.
#
# Output folder: trace.jsonl (one JSON object per time step), summary.json, run.txt (the
# one-line result), trace.png (task assignment and expected pure reward over the whole run, the
# paper's Fig. 8), trace_first30.png (the first 30 steps), snapshots.png and step_0000.png
# (rviz-like pictures from dtpp_render); with --mode ros|physics also planner_<id>.jsonl and
# roslaunch.log. Formats: docs/loop.md.
# Environment: DTPP_WS (workspace, see build.sh and workspace.sh).
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

mode=offline
out=""
seed=1
steps=100
scenario="$repo/scenarios/turtlebot_experiment.yaml"
build=1

usage() { sed -n '2,/^set -euo/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die() { echo "demo.sh: $*" >&2; exit 2; }

while [ $# -gt 0 ]; do
  case "$1" in
    --mode) [ $# -ge 2 ] || die "--mode needs a value"; mode=$2; shift 2 ;;
    --out) [ $# -ge 2 ] || die "--out needs a value"; out=$2; shift 2 ;;
    --seed) [ $# -ge 2 ] || die "--seed needs a value"; seed=$2; shift 2 ;;
    --steps) [ $# -ge 2 ] || die "--steps needs a value"; steps=$2; shift 2 ;;
    --scenario) [ $# -ge 2 ] || die "--scenario needs a value"; scenario=$2; shift 2 ;;
    --no-build) build=0; shift ;;
    -h|--help) usage; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done
[[ "$seed" =~ ^[0-9]+$ ]] || die "--seed must be a non-negative integer, got '$seed'"
[[ "$steps" =~ ^[0-9]+$ ]] || die "--steps must be a non-negative integer, got '$steps'"
[ -f "$scenario" ] || die "scenario file '$scenario' not found"
scenario=$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")

case "$mode" in
  offline|ros|physics) ;;
  *) die "unknown --mode '$mode' (available: offline, ros, physics)" ;;
esac

if [ "$build" = 1 ]; then
  targets="dtpp_run dtpp_render_tool"
  case "$mode" in
    ros) targets="$targets planner_node kinematic_simulator_node dtpp_generate_messages" ;;
    physics) targets="$targets planner_node simulator_node dtpp_generate_messages" ;;
  esac
  ws=$(DTPP_TARGETS="$targets" "$repo/launch_scripts/build.sh" | tail -n 1)
else
  ws=$("$repo/launch_scripts/workspace.sh")
fi
bin="$ws/devel/lib/dtpp"
[ -x "$bin/dtpp_run" ] || die "dtpp_run was not built in $bin"

[ -n "$out" ] || out="out/demo-$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
out=$(cd "$out" && pwd)

run_offline() {
  local name move_cost
  name=$(basename "$scenario" .yaml)
  move_cost=$(/usr/bin/python3 -c 'import sys, yaml
print((yaml.safe_load(open(sys.argv[1])).get("model") or {}).get("move_cost", 1.0))' "$scenario")
  "$bin/dtpp_run" --scenario "$scenario" --seed "$seed" --steps "$steps" \
    --trace "$out/trace.jsonl" --summary "$out/summary.json" | tee "$out/run.txt" >&2
  /usr/bin/python3 "$repo/scripts/plot_trace.py" "$out/trace.jsonl" -o "$out/trace.png" \
    --move-cost "$move_cost" --title "$name, seed $seed (dtpp_run, offline)"
  /usr/bin/python3 "$repo/scripts/plot_trace.py" "$out/trace.jsonl" -o "$out/trace_first30.png" \
    --move-cost "$move_cost" --t-max 30 --title "$name, seed $seed, t = 0..30"
  # rviz-like pictures, rendered offscreen: a contact sheet of the first steps and one frame.
  "$bin/dtpp_render" --scenario "$scenario" --trace "$out/trace.jsonl" --sheet 0,2,4,6 \
    -o "$out/snapshots.png" >&2
  "$bin/dtpp_render" --scenario "$scenario" --trace "$out/trace.jsonl" --step 0 \
    -o "$out/step_0000.png" >&2
}

# The full node graph: one planner process per robot over LCM (in a private network namespace),
# the kinematic (ros) or ODE physics (physics) simulator; then the offline run for comparison.
run_graph() {
  local launch physics name
  name=$(basename "$scenario" .yaml)
  launch="$name.launch"
  [ -f "$repo/launch_scripts/$launch" ] || die "no launch file launch_scripts/$launch for this scenario"
  physics=false
  [ "$mode" = physics ] && physics=true
  # A fresh team key per run (issue 13): the planners authenticate every LCM message with it.
  "$repo/launch_scripts/make_team_key.sh" "$out/team.key"
  "$repo/launch_scripts/netns_run.sh" bash -c "source '$ws/devel/setup.bash' && roslaunch dtpp $launch \
      scenario:='$scenario' seed:=$seed steps:=$steps physics:=$physics sim_time:=$physics \
      team_key_file:='$out/team.key' \
      record:='$out/planner' exit_when_done:=true" > "$out/roslaunch.log" 2>&1 || true
  ls "$out"/planner_*.jsonl > /dev/null 2>&1 || die "the node graph wrote no records (see $out/roslaunch.log)"
  echo "demo.sh: node graph done; per-robot records in $out/planner_<id>.jsonl" >&2
}

case "$mode" in
  offline) run_offline ;;
  ros|physics)
    run_graph
    run_offline
    /usr/bin/python3 "$repo/scripts/compare_records.py" "$out/trace.jsonl" "$out"/planner_*.jsonl >&2 ||
      echo "demo.sh: the decentralized run differs from the offline run (see above)" >&2
    ;;
esac

echo "demo.sh: wrote $(cd "$out" && ls | tr '\n' ' ')" >&2
echo "$out"

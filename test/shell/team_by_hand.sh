#!/usr/bin/env bash
# The README's hand-typed team ("Running a team by hand"), typed by a script: every "terminal" is
# its own `launch_scripts/netns_shell.sh NAME -- ...` joining one named namespace, and every
# node is started with rosrun under its default name. Checks, synchronising on records and exit
# statuses (never on fixed sleeps):
#  1. roscore + kinematic_simulator_node + two planners run to the end and decide exactly what
#     dtpp_run decides (step_checker, the rostests' checker).
#  2. Ctrl-C (SIGINT) ends a planner in the middle of a run: exit 130, "interrupted (Ctrl-C)";
#     the other one goes on alone once the team has dropped it.
#  3. A second planner for robot 1 under another name is refused: exit 6, "already has a planner".
#  4. The ROS master killed: the remaining planner says so and exits 7.
#  5. A second planner started with the same default name: ROS shuts the first down, which says
#     so and exits 6; killing the simulator (SIGKILL) then ends the new one: exit 8.
# Usage: test/shell/team_by_hand.sh DEVEL_DIR   (the workspace's devel/ with dtpp built)
set -euo pipefail
devel=$(cd "$1" && pwd)
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
ns=dtpp-test-$$
logs=$(mktemp -d)
shell="$repo/launch_scripts/netns_shell.sh"
cleanup() { "$shell" --delete "$ns" 2> /dev/null || true; }
trap cleanup EXIT
fail() {
  echo "team_by_hand: FAIL: $*"
  for f in "$logs"/*.log; do echo "--- $f"; tail -n 15 "$f"; done
  exit 1
}

# term NAME CMD...: a new "terminal" in the namespace running CMD (the workspace sourced).
# Everything is exec'd, so $! is the process of CMD itself (rosrun execs the node).
term() {
  local name=$1
  shift
  "$shell" "$ns" -- bash -c "source '$devel/setup.bash' && exec $*" > "$logs/$name.log" 2>&1 &
}
# until_true SECONDS CMD...: polls CMD every 0.2 s until it succeeds; false after SECONDS.
until_true() {
  local deadline=$((SECONDS + $1))
  shift
  until "$@"; do
    [ $SECONDS -lt $deadline ] || return 1
    sleep 0.2
  done
}
lines() { [ -f "$1" ] && [ "$(wc -l < "$1")" -ge "$2" ]; }
exited() { ! kill -0 "$1" 2> /dev/null; }
# expect_exit PID STATUS SECONDS LOG TEXT: PID ends within SECONDS with STATUS and LOG has TEXT.
expect_exit() {
  until_true "$3" exited "$1" || fail "$4 did not exit within $3 s"
  local rc=0
  wait "$1" || rc=$?
  [ "$rc" = "$2" ] || fail "$4 exited with $rc, expected $2"
  grep -q "$5" "$logs/$4.log" || fail "$4.log does not say '$5'"
  echo "ok: $4 exited with $2: $(grep -m1 "$5" "$logs/$4.log" | sed 's/\x1b\[[0-9;]*m//g')"
}
# nspids PATTERN: processes of our namespace whose command line matches PATTERN (pgrep alone
# would see every namespace: process ids are not private).
nspids() {
  local p
  for p in $("$shell" --pids "$ns"); do
    tr '\0' ' ' < "/proc/$p/cmdline" 2> /dev/null | grep -qE "$1" && echo "$p"
  done
  return 0
}
gone() { [ -z "$(nspids "$1")" ]; }
rosmaster_up() { "$shell" "$ns" -- bash -c "source '$devel/setup.bash' && rosparam list" > /dev/null 2>&1; }

sc=$repo/test/data/runtime/turtlebot_small.yaml
common="_scenario:=$sc _seed:=4"

echo "== 1. a team by hand reproduces dtpp_run"
term roscore roscore
until_true 60 rosmaster_up || fail "roscore did not start"
term simulator rosrun dtpp kinematic_simulator_node $common
sim=$!
term planner_1 rosrun dtpp planner_node _robot_id:=1 $common _steps:=25 _record:=$logs/team_1.jsonl
p1=$!
term planner_2 rosrun dtpp planner_node _robot_id:=2 $common _steps:=25 _record:=$logs/team_2.jsonl
p2=$!
expect_exit $p1 0 240 planner_1 "done, 0 digest mismatches"
expect_exit $p2 0 60 planner_2 "done, 0 digest mismatches"
grep -q "File system loop" "$logs"/*.log && fail "rosrun crawled a loop"
term step_checker rosrun dtpp step_checker $common _steps:=25 \
  _records:=$logs/team_1.jsonl,$logs/team_2.jsonl _timeout:=30
checker=$!
until_true 120 exited $checker || fail "step_checker did not finish"
wait $checker || fail "step_checker: the team did not reproduce dtpp_run"
echo "ok: 2 planners x 26 steps identical to dtpp_run"

echo "== 2. Ctrl-C ends a planner mid-run; the other goes on alone"
# A new team starts at step 0: a new simulator, which completes a step without a robot that is
# gone after 1 s.
kill -INT $sim
until_true 20 exited $sim || fail "the simulator did not stop"
term simulator rosrun dtpp kinematic_simulator_node $common _step_timeout:=1
sim=$!
long="$common _steps:=100000 _member_timeout:=2"
term planner_1 rosrun dtpp planner_node _robot_id:=1 $long _record:=$logs/long_1.jsonl
p1=$!
term planner_2 rosrun dtpp planner_node _robot_id:=2 $long _record:=$logs/long_2.jsonl
p2=$!
until_true 120 lines "$logs/long_2.jsonl" 3 || fail "the long team did not start"
kill -INT $p2
expect_exit $p2 130 15 planner_2 "interrupted (Ctrl-C); leaving the team"
alone() { grep -q '"members":\[1\]' "$logs/long_1.jsonl"; }
until_true 60 alone || fail "planner 1 did not go on without planner 2"
echo "ok: planner 1 steps on with members [1]"

echo "== 3. a second planner for robot 1 (another name) is refused"
term duplicate rosrun dtpp planner_node _robot_id:=1 __name:=another_planner $long
expect_exit $! 6 60 duplicate "already has a planner: /planner_1"

echo "== 4. the ROS master disappears"
kill -KILL $(nspids 'rosmaster|rosout')
expect_exit $p1 7 30 planner_1 "has been unreachable"

echo "== 5. the same default name twice; the simulator disappears"
kill -INT $(nspids 'roscore|kinematic_simulator_node') 2> /dev/null || true
until_true 30 gone 'roscore|rosmaster|kinematic_simulator_node' || fail "the old graph did not stop"
term roscore2 roscore
until_true 60 rosmaster_up || fail "roscore did not restart"
term simulator2 rosrun dtpp kinematic_simulator_node $common _step_timeout:=1
sim=$!
solo="$long _startup_timeout:=1 _robot_timeout:=2"
term first rosrun dtpp planner_node _robot_id:=1 $solo _record:=$logs/solo_1.jsonl
first=$!
until_true 120 lines "$logs/solo_1.jsonl" 2 || fail "the planner alone did not start"
term second rosrun dtpp planner_node _robot_id:=1 $solo _record:=$logs/solo_2.jsonl
second=$!
expect_exit $first 6 30 first "ROS shut this node down"
until_true 120 lines "$logs/solo_2.jsonl" 1 || fail "the second planner did not take over"
kill -KILL $sim
expect_exit $second 8 30 second "the simulator is gone"
echo "team_by_hand: all checks passed"

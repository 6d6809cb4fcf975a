#!/usr/bin/env bash
# Opens a shell (or runs a command) in a NAMED, persistent private network namespace: loopback
# only, multicast on lo and 224.0.0.0/4 routed to it (what LCM's udpm provider needs). The first
# call creates the namespace; every later call with the same name, from any terminal, joins it,
# so several terminals share one ROS master and one LCM team and nothing leaves the machine.
# netns_run.sh, by contrast, makes a fresh namespace per command.
#
# Usage: launch_scripts/netns_shell.sh [NAME] [-- COMMAND [ARG...]]
#        launch_scripts/netns_shell.sh --delete [NAME]
#        launch_scripts/netns_shell.sh --list
#        launch_scripts/netns_shell.sh --pids [NAME]
#   NAME       namespace name (default: dtpp); letters, digits, '-', '_'
#   COMMAND    run it in the namespace instead of an interactive shell
#   --pids     print the ids of the processes in the namespace (process ids are not private:
#              kill these rather than by name, which would reach other namespaces)
#   --delete   end every process still in the namespace (SIGINT, then SIGTERM after 5 s, then
#              SIGKILL after 10 s) and remove it
# Inside: ROS_HOSTNAME=localhost, ROS_MASTER_URI=http://localhost:11311, ROS_IP unset,
# DTPP_IN_NETNS=1, DTPP_NETNS=NAME; an interactive shell also sources the workspace's
# devel/setup.bash (launch_scripts/workspace.sh) when it has been built, and shows
# "(netns NAME)" in its prompt.
# Root: the namespace is `ip netns add dtpp-NAME` (/run/netns/dtpp-NAME). Others: a holder
# process `unshare -rn` (pid in ${TMPDIR:-/tmp}/dtpp-netns-<uid>-NAME.pid) that others enter
# with nsenter; --delete ends it.
# Exit status: the command's or the shell's; 2 for a bad argument.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
die() { echo "netns_shell.sh: $*" >&2; exit 2; }

action=enter
case "${1:-}" in
  --delete) action=delete; shift ;;
  --list) action=list; shift ;;
  --pids) action=pids; shift ;;
  -h|--help) sed -n '2,/^set -euo/{/^#/p}' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
esac
name=dtpp
if [ $# -gt 0 ] && [ "$1" != "--" ]; then name=$1; shift; fi
[[ "$name" =~ ^[A-Za-z0-9_-]+$ ]] || die "bad namespace name '$name' (letters, digits, '-', '_')"
if [ $# -gt 0 ]; then
  [ "$1" = "--" ] || die "unexpected argument '$1' (put the command after --)"
  shift
fi

root=0
[ "$(id -u)" -eq 0 ] && root=1
netns=dtpp-$name
pidfile=${TMPDIR:-/tmp}/dtpp-netns-$(id -u)-$name.pid

setup_lo='ip link set lo up multicast on && ip route replace 224.0.0.0/4 dev lo'

holder_alive() {
  [ -f "$pidfile" ] && kill -0 "$(cat "$pidfile")" 2>/dev/null
}

if [ "$action" = list ]; then
  if [ $root = 1 ]; then ip netns list | sed -n 's/^dtpp-\([^ ]*\).*/\1/p'; fi
  for f in "${TMPDIR:-/tmp}"/dtpp-netns-"$(id -u)"-*.pid; do
    [ -f "$f" ] && kill -0 "$(cat "$f")" 2>/dev/null && basename "$f" .pid | sed "s/^dtpp-netns-$(id -u)-//"
  done
  exit 0
fi

# Processes (other than the holder) whose network namespace is the one of pid $1.
pids_in() {
  local ns p
  ns=$(readlink "/proc/$1/ns/net") || return 0
  for p in /proc/[0-9]*; do
    p=${p#/proc/}
    [ "$p" != "$1" ] && [ "$(readlink "/proc/$p/ns/net" 2>/dev/null)" = "$ns" ] && echo "$p"
  done
  return 0
}

# Ends every process of the namespace: SIGINT (a clean stop for planners and roslaunch), SIGTERM
# after 5 s, SIGKILL after 10 s.
end_processes() {
  local sig pids
  for sig in INT TERM KILL; do
    pids=$("$@")
    [ -z "$pids" ] && return 0
    kill -s $sig $pids 2>/dev/null || true
    for _ in $(seq 50); do
      [ -z "$("$@")" ] && return 0
      sleep 0.1
    done
  done
}

if [ "$action" = pids ]; then
  if [ $root = 1 ] && ip netns list | grep -qx "$netns\( .*\)\?"; then
    ip netns pids "$netns"
  elif holder_alive; then
    pids_in "$(cat "$pidfile")"
  fi
  exit 0
fi

if [ "$action" = delete ]; then
  if [ $root = 1 ] && ip netns list | grep -qx "$netns\( .*\)\?"; then
    end_processes ip netns pids "$netns"
    ip netns delete "$netns"
    echo "netns_shell.sh: deleted namespace $name" >&2
  elif holder_alive; then
    end_processes pids_in "$(cat "$pidfile")"
    kill "$(cat "$pidfile")"
    rm -f "$pidfile"
    echo "netns_shell.sh: deleted namespace $name" >&2
  else
    echo "netns_shell.sh: no namespace $name" >&2
  fi
  exit 0
fi

# Create the namespace if it does not exist yet (idempotent; the loopback set-up is repeated).
# The lock serialises terminals that start at the same moment.
exec 9> "${TMPDIR:-/tmp}/dtpp-netns-$(id -u)-$name.lock"
flock 9
if [ $root = 1 ]; then
  ip netns list | grep -qx "$netns\( .*\)\?" || ip netns add "$netns"
  ip netns exec "$netns" sh -c "$setup_lo"
  enter=(ip netns exec "$netns")
else
  if ! holder_alive; then
    # The holder owns the user and network namespace; setsid: it outlives this terminal.
    setsid unshare -rn -- sh -c "$setup_lo && exec sleep infinity" </dev/null >/dev/null 2>&1 &
    echo $! > "$pidfile"
    for _ in $(seq 50); do
      [ "$(readlink /proc/$!/ns/net 2>/dev/null)" != "$(readlink /proc/$$/ns/net)" ] && break
      sleep 0.1
    done
  fi
  enter=(nsenter --preserve-credentials -U -n -t "$(cat "$pidfile")")
fi
exec 9>&-

export DTPP_IN_NETNS=1 DTPP_NETNS="$name" ROS_HOSTNAME=localhost
export ROS_MASTER_URI=http://localhost:11311
unset ROS_IP
export PATH=/usr/bin:$PATH  # roslaunch, rostest, catkin: Debian's python3 with the ROS modules

if [ $# -gt 0 ]; then
  exec "${enter[@]}" "$@"
fi

# Interactive: the user's ~/.bashrc, then the workspace, then the prompt marker.
rc=$(mktemp "${TMPDIR:-/tmp}/dtpp-netns-rc.XXXXXX")
ws=$("$here/workspace.sh" 2>/dev/null || true)
{
  echo '[ -f ~/.bashrc ] && . ~/.bashrc'
  if [ -n "$ws" ] && [ -f "$ws/devel/setup.bash" ]; then
    echo ". '$ws/devel/setup.bash'"
  fi
  echo "rm -f '$rc'"
  echo "PS1=\"(netns $name) \${PS1:-\\\$ }\""
} > "$rc"
echo "netns_shell.sh: in namespace '$name' (loopback only); ROS master http://localhost:11311" >&2
exec "${enter[@]}" bash --rcfile "$rc" -i

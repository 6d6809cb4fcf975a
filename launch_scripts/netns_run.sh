#!/bin/sh
# Runs a command inside a private network namespace that has only the loopback interface, with
# multicast enabled on it and the 224.0.0.0/4 route LCM's udpm provider needs. Nothing in the
# namespace can reach a real network; it disappears when the command exits.
#
# Usage: launch_scripts/netns_run.sh [--no-route] COMMAND [ARG...]
#   --no-route  bring lo up but add no multicast route (to test the fail-fast path)
# Exit status: the command's (unshare's own error status if the namespace cannot be made).
#
# ROS inside: ROS_HOSTNAME=localhost, ROS_IP unset, ROS_MASTER_URI=http://localhost:11311 unless
# already set to a localhost URI.
set -eu

route=1
if [ "${1:-}" = "--no-route" ]; then
  route=0
  shift
fi
if [ "$#" -eq 0 ]; then
  echo "usage: $0 [--no-route] COMMAND [ARG...]" >&2
  exit 2
fi

if [ "${DTPP_NETNS_INNER:-}" != "1" ]; then
  # Root can create a network namespace directly; others need a user namespace (-r).
  if [ "$(id -u)" -eq 0 ]; then flags="-n"; else flags="-rn"; fi
  export DTPP_NETNS_INNER=1 DTPP_NETNS_ROUTE="$route"
  exec unshare $flags -- "$0" "$@"
fi

ip link set lo up multicast on
if [ "${DTPP_NETNS_ROUTE:-1}" = "1" ]; then
  ip route add 224.0.0.0/4 dev lo
fi
unset DTPP_NETNS_INNER DTPP_NETNS_ROUTE
export DTPP_IN_NETNS=1
export ROS_HOSTNAME=localhost
unset ROS_IP
case "${ROS_MASTER_URI:-}" in
  http://localhost:*|http://127.0.0.1:*) ;;
  *) export ROS_MASTER_URI=http://localhost:11311 ;;
esac
exec "$@"

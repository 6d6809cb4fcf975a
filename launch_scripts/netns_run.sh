#!/usr/bin/env bash
# Runs a command in a private network namespace whose only interface is loopback, with multicast
# routed to lo, so LCM (udpm, ttl=0) and ROS traffic can never leave the machine.
set -euo pipefail
if [ "${DTPP_IN_NETNS:-0}" = "1" ]; then exec "$@"; fi
exec unshare -n -- env DTPP_IN_NETNS=1 ROS_HOSTNAME=localhost ROS_MASTER_URI=http://localhost:11311 \
  bash -c 'ip link set lo up multicast on && ip route add 224.0.0.0/4 dev lo && exec "$@"' netns_run "$@"

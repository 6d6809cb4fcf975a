#!/bin/sh
# Writes a new random team key (32 bytes from /dev/urandom as 64 hex characters, mode 0600) to
# FILE, for the planners' ~team_key_file parameter or $DTPP_TEAM_KEY_FILE (issue 13). Every robot
# of a team needs the same key; anyone holding it can speak for any robot.
# Usage: launch_scripts/make_team_key.sh FILE
set -eu
if [ "$#" -ne 1 ]; then
  echo "usage: $0 FILE" >&2
  exit 2
fi
umask 077
head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' > "$1"

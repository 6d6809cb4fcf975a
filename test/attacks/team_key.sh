#!/bin/sh
# rostest helper: creates the team key FILE once (launch_scripts/make_team_key.sh) and prints its
# path, for <param name="team_key_file" command="team_key.sh FILE"/> in every planner.
set -eu
[ -f "$1" ] || "$(dirname "$0")/../../launch_scripts/make_team_key.sh" "$1"
printf '%s' "$1"

#!/usr/bin/env bash
# Checks dtpp's packaging keys offline: every key of package.xml resolves with Debian's rosdep
# against rosdep/debian-bookworm.yaml (a private rosdep cache; the online ROS index is never
# contacted), and every Debian package it resolves to exists and is installed by
# launch_scripts/install_deps.sh. Prints one line per key; exit 1 on the first kind of failure.
# Usage: launch_scripts/rosdep_check.sh   (needs python3-rosdep2: install_deps.sh)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd -P)
export PATH=/usr/bin:$PATH
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/sources.list.d"
echo "yaml file://$repo/rosdep/debian-bookworm.yaml" > "$tmp/sources.list.d/10-dtpp.list"
printf 'type: index\nversion: 4\ndistributions: {}\n' > "$tmp/index-v4.yaml"
export ROSDEP_SOURCE_PATH=$tmp/sources.list.d ROS_HOME=$tmp/home
export ROSDISTRO_INDEX_URL=file://$tmp/index-v4.yaml
unset ROS_DISTRO
os=debian:bookworm
rosdep update > "$tmp/update.log" 2>&1 || { cat "$tmp/update.log" >&2; exit 1; }

mkdir -p "$tmp/pkg"  # package.xml alone: test/downstream is a package too
cp "$repo/package.xml" "$tmp/pkg/"
mapfile -t keys < <(rosdep keys --from-paths "$tmp/pkg" --os=$os 2>/dev/null | sort -u)
[ ${#keys[@]} -gt 10 ] || { echo "rosdep_check: rosdep keys found only ${#keys[@]} keys" >&2; exit 1; }
# The Debian packages install_deps.sh installs (its packages=( ... ) list and extra_packages.txt).
listed=$(sed -n '/^packages=(/,/^)/p' "$repo/launch_scripts/install_deps.sh" | grep -v '^\s*#' |
  tr ' ' '\n' | grep -v '^\s*$'; grep -v '^\s*#' "$repo/launch_scripts/extra_packages.txt")
failed=0
for key in "${keys[@]}"; do
  if ! out=$(rosdep resolve "$key" --os=$os 2>&1); then
    echo "FAIL $key: rosdep cannot resolve it: $(echo "$out" | tail -n 1)"
    failed=1
    continue
  fi
  pkgs=$(echo "$out" | grep -v '^#' | tr '\n' ' ')
  for p in $pkgs; do
    if ! apt-cache show "$p" > /dev/null 2>&1; then
      echo "FAIL $key -> $p: no such Debian package"
      failed=1
    elif ! grep -qx "$p" <<< "$listed"; then
      echo "FAIL $key -> $p: not in install_deps.sh's package list"
      failed=1
    fi
  done
  echo "ok   $key -> $pkgs"
done
[ $failed = 0 ] && echo "rosdep_check: all ${#keys[@]} keys of package.xml resolve on $os"
exit $failed

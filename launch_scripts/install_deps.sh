#!/usr/bin/env bash
# Installs (idempotently) every Debian 12 package dtpp needs: ROS Noetic from Debian's own packages,
# LCM, ODE, OSMesa, Eigen and the libraries listed below. Only missing packages are installed.
# Ubuntu 20.04 with ros-noetic-* packages: see README.md ("Installing on Ubuntu 20.04").
set -euo pipefail

packages=(
  # build tools
  build-essential cmake pkg-config clang-format
  # ROS Noetic (Debian packages)
  ros-core-dev catkin python3-catkin-pkg libroscpp-dev python3-rospy librostest-dev python3-rostest
  libtf2-dev libtf2-ros-dev python3-tf2-ros ros-message-generation ros-message-runtime python3-genpy
  libstd-msgs-dev python3-std-msgs libgeometry-msgs-dev python3-geometry-msgs
  libnav-msgs-dev python3-nav-msgs libvisualization-msgs-dev python3-visualization-msgs
  libros-rosgraph-msgs-dev python3-rosgraph-msgs ros-nav-msgs ros-visualization-msgs
  # ROS tools the README uses: rosrun, roslaunch, rviz, robot_state_publisher; rosdep (packaging
  # check, launch_scripts/rosdep_check.sh)
  rosbash python3-roslaunch rviz ros-robot-state-publisher python3-rosdep2
  # messaging, physics, rendering
  liblcm-dev liblcm-bin libglib2.0-dev libode-dev libosmesa6-dev libfreetype-dev fonts-dejavu-core
  libpng-dev
  # team message authentication (keyed BLAKE2b, crypto_generichash)
  libsodium-dev
  # numerics, parsing
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libnlopt-cxx-dev
  ros-std-srvs libstd-srvs-dev python3-std-srvs
  # tests, plots, private network namespaces
  libgtest-dev googletest python3-matplotlib python3-numpy python3-yaml iproute2 util-linux
  # the code-size check (test/shell/code_size_check.sh): function extents
  universal-ctags
  # rviz, robot models, bags; the rviz screenshot test (Xvfb, ImageMagick's import)
  rviz ros-robot-state-publisher liburdf-dev python3-rosbag x11-utils xvfb imagemagick
  python3-geometry-msgs python3-nav-msgs python3-tf2-ros python3-visualization-msgs
)
extra=()
if [ -f "$(dirname "$0")/extra_packages.txt" ]; then
  mapfile -t extra < <(grep -v '^\s*#' "$(dirname "$0")/extra_packages.txt" | grep -v '^\s*$')
fi

missing=()
for p in "${packages[@]}" "${extra[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install_deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

# rosdep rules for Debian 12 (bookworm), whose ROS Noetic comes from Debian's own packages
# (libroscpp-dev, python3-rospy, ...) rather than ros-noetic-*: the ROS rosdep database maps ROS
# package keys to ros-noetic-* on Ubuntu only, and Debian ships no rosdep data. Every key of
# package.xml is here. System keys use the names of the ROS database (rosdep/base.yaml,
# python.yaml), with Debian's packages; fonts-dejavu-core has no key there. Used by
# launch_scripts/rosdep_check.sh (README.md, "Packaging"); install_deps.sh installs the same.
# ROS packages
catkin: {debian: {bookworm: [catkin]}}
message_generation: {debian: {bookworm: [ros-message-generation]}}
message_runtime: {debian: {bookworm: [ros-message-runtime]}}
roscpp: {debian: {bookworm: [libroscpp-dev]}}
rospy: {debian: {bookworm: [python3-rospy]}}
roslaunch: {debian: {bookworm: [python3-roslaunch]}}
rosbash: {debian: {bookworm: [rosbash]}}
rostest: {debian: {bookworm: [librostest-dev, python3-rostest]}}
std_msgs: {debian: {bookworm: [libstd-msgs-dev, python3-std-msgs]}}
std_srvs: {debian: {bookworm: [libstd-srvs-dev, python3-std-srvs]}}
geometry_msgs: {debian: {bookworm: [libgeometry-msgs-dev, python3-geometry-msgs]}}
nav_msgs: {debian: {bookworm: [libnav-msgs-dev, python3-nav-msgs]}}
visualization_msgs: {debian: {bookworm: [libvisualization-msgs-dev, python3-visualization-msgs]}}
rosgraph_msgs: {debian: {bookworm: [libros-rosgraph-msgs-dev, python3-rosgraph-msgs]}}
tf2: {debian: {bookworm: [libtf2-dev]}}
tf2_ros: {debian: {bookworm: [libtf2-ros-dev, python3-tf2-ros]}}
rviz: {debian: {bookworm: [rviz]}}
robot_state_publisher: {debian: {bookworm: [ros-robot-state-publisher]}}
rosbag: {debian: {bookworm: [python3-rosbag]}}
# System libraries and tools (keys of the ROS rosdep database)
pkg-config: {debian: {bookworm: [pkg-config]}}
cli11: {debian: {bookworm: [libcli11-dev]}}
eigen: {debian: {bookworm: [libeigen3-dev]}}
yaml-cpp: {debian: {bookworm: [libyaml-cpp-dev]}}
nlohmann-json-dev: {debian: {bookworm: [nlohmann-json3-dev]}}
liblcm-dev: {debian: {bookworm: [liblcm-dev]}}
opende: {debian: {bookworm: [libode-dev]}}
coinor-libipopt-dev: {debian: {bookworm: [coinor-libipopt-dev]}}
libnlopt-cxx-dev: {debian: {bookworm: [libnlopt-cxx-dev]}}
libosmesa6-dev: {debian: {bookworm: [libosmesa6-dev]}}
libfreetype6-dev: {debian: {bookworm: [libfreetype-dev]}}
libpng-dev: {debian: {bookworm: [libpng-dev]}}
libsodium-dev: {debian: {bookworm: [libsodium-dev]}}
x11-utils: {debian: {bookworm: [x11-utils]}}
xvfb: {debian: {bookworm: [xvfb]}}
imagemagick: {debian: {bookworm: [imagemagick]}}
gtest: {debian: {bookworm: [libgtest-dev]}}
python3-matplotlib: {debian: {bookworm: [python3-matplotlib]}}
python3-numpy: {debian: {bookworm: [python3-numpy]}}
python3-yaml: {debian: {bookworm: [python3-yaml]}}
iproute2: {debian: {bookworm: [iproute2]}}
util-linux: {debian: {bookworm: [util-linux]}}
# Not in the ROS rosdep database
fonts-dejavu-core: {debian: {bookworm: [fonts-dejavu-core]}}

<?xml version="1.0"?>
<package format="3">
  <name>dtpp</name>
  <version>0.1.0</version>
  <description>
    Decentralized task and path planning (DTPP) for robot teams on uncertain grid worlds:
    MOMDP policy synthesis, max-sum task allocation over LCM, forward-DP local conflict
    resolution, an ODE physics simulator for Segways and turtlebots, and an OSMesa renderer.
  </description>
  <maintainer email="dtpp@example.org">dtpp developers</maintainer>
  <license>BSD-3-Clause</license>

  <!-- Keys: ROS packages by name; system libraries by their key in the ROS rosdep database
       (rosdep/base.yaml, python.yaml). Debian 12 resolves them offline with
       rosdep/debian-bookworm.yaml (README.md, "Packaging"); launch_scripts/install_deps.sh
       installs the same Debian packages. -->
  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>pkg-config</build_depend>
  <build_depend>cli11</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>roscpp</depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <!-- Exported with the core libraries (headers and link). -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>nlohmann-json-dev</depend>
  <!-- Team transport, physics, Segway MPC, renderer. -->
  <depend>liblcm-dev</depend>
  <depend>opende</depend>
  <depend>coinor-libipopt-dev</depend>
  <depend>libnlopt-cxx-dev</depend>
  <depend>libsodium-dev</depend>
  <depend>libosmesa6-dev</depend>
  <depend>libfreetype6-dev</depend>
  <depend>libpng-dev</depend>

  <!-- What the launch files, scripts and README recipes run. -->
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>fonts-dejavu-core</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>iproute2</exec_depend>
  <exec_depend>util-linux</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>x11-utils</exec_depend>
  <test_depend>xvfb</test_depend>
  <test_depend>imagemagick</test_depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
</package>

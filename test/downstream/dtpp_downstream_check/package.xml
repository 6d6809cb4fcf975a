<?xml version="1.0"?>
<package format="3">
  <name>dtpp_downstream_check</name>
  <version>0.1.0</version>
  <description>A downstream catkin package of dtpp (test only): links dtpp_model and synthesizes
    the policies of a scenario, to check what dtpp exports from its devel and install spaces.</description>
  <maintainer email="dtpp@example.org">dtpp developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>dtpp</depend>
</package>

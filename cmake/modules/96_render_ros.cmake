# Live rendering (issue 8): scene markers for rviz (dtpp_ros_markers, 90_ros.cmake), the
# trace_player and snapshot_node executables; the snapshot rostest is registered in
# 99_rostests.cmake. Only snapshot_node renders pixels (dtpp_render: OSMesa); trace_player needs
# the scene description only.
if(NOT TARGET dtpp_ros OR NOT TARGET dtpp_render)
  message(WARNING "96_render_ros: needs the 60_render and 90_ros fragments; skipped")
  return()
endif()

dtpp_ros_library(NAME dtpp_ros_trace_player FILES trace_player DEPS dtpp_scene dtpp_ros_markers)
dtpp_ros_library(NAME dtpp_ros_snapshot FILES snapshot_node marker_scene
                 DEPS dtpp_render dtpp_ros_markers)
dtpp_ros_node(NAME trace_player MAIN src/nodes/trace_player_main.cpp LIBS dtpp_ros_trace_player)
dtpp_ros_node(NAME snapshot_node MAIN src/nodes/snapshot_main.cpp LIBS dtpp_ros_snapshot)

if(CATKIN_ENABLE_TESTING)
  add_executable(snapshot_checker EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/ros/snapshot_checker.cpp)
  target_link_libraries(snapshot_checker dtpp_record_check dtpp_ros gtest)
  add_dependencies(tests snapshot_checker)
endif()

# Unit tests of the marker conversions (no ROS master).
dtpp_gtests(DIR test/render_ros LIBS dtpp_ros_snapshot)

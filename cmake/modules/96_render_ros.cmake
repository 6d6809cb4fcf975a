# Live rendering (issue 8): scene markers for rviz, the trace_player and snapshot_node executables
# and the snapshot rostest. scene_markers.cpp, marker_scene.cpp, snapshot_node.cpp and
# trace_player.cpp live in src/ros and are therefore part of dtpp_ros (90_ros.cmake); they need
# the renderer (60_render.cmake) and std_srvs (the ~snap service).
if(NOT TARGET dtpp_ros OR NOT TARGET dtpp_render)
  message(WARNING "96_render_ros: needs the 60_render and 90_ros fragments; skipped")
  return()
endif()
find_package(std_srvs REQUIRED)
target_include_directories(dtpp_ros PUBLIC ${std_srvs_INCLUDE_DIRS})
target_link_libraries(dtpp_ros PUBLIC dtpp_render)

add_executable(trace_player ${PROJECT_SOURCE_DIR}/src/nodes/trace_player_main.cpp)
add_executable(snapshot_node ${PROJECT_SOURCE_DIR}/src/nodes/snapshot_main.cpp)
foreach(node trace_player snapshot_node)
  target_link_libraries(${node} dtpp_ros)
  install(TARGETS ${node} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_executable(snapshot_checker EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/ros/snapshot_checker.cpp)
  target_link_libraries(snapshot_checker dtpp_ros gtest)
  add_dependencies(tests snapshot_checker)
  # 90_ros.cmake registers every test/ros/*.test; register ours only if it did not.
  set(snapshot_test_target run_tests_${PROJECT_NAME}_rostest_test_ros_snapshot.test)
  if(TARGET ${snapshot_test_target})
    add_dependencies(${snapshot_test_target} snapshot_checker snapshot_node trace_player)
  else()
    add_rostest(${PROJECT_SOURCE_DIR}/test/ros/snapshot.test
                DEPENDENCIES snapshot_checker snapshot_node trace_player)
  endif()
endif()

# Unit tests of the marker conversions (no ROS master).
dtpp_gtests(DIR test/render_ros LIBS dtpp_ros)

# Planner markers (issue 8, live part): the rostest test/ros/planner_markers.test checks the
# MarkerArrays planner_node publishes on /dtpp/markers. 90_ros.cmake builds only step_checker
# and registers every test/ros/*.test; this fragment adds the test's checker and hooks it to the
# test target (or registers the test if 90_ros did not). The record files are read with 90_ros's
# dtpp_record_check (test/ros/record_check.hpp).
if(NOT TARGET dtpp_ros OR NOT CATKIN_ENABLE_TESTING)
  return()
endif()
if(NOT TARGET dtpp_record_check)
  message(WARNING "97_markers_test: needs dtpp_record_check from 90_ros.cmake; skipped")
  return()
endif()

find_package(rostest REQUIRED)
add_executable(marker_checker EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/ros/marker_checker.cpp)
target_link_libraries(marker_checker dtpp_record_check dtpp_ros gtest)
add_dependencies(marker_checker ${PROJECT_NAME}_generate_messages_cpp)
add_dependencies(tests marker_checker)

set(markers_test_target run_tests_${PROJECT_NAME}_rostest_test_ros_planner_markers.test)
if(TARGET ${markers_test_target})
  add_dependencies(${markers_test_target} marker_checker)
else()
  add_rostest(${PROJECT_SOURCE_DIR}/test/ros/planner_markers.test
              DEPENDENCIES marker_checker planner_node kinematic_simulator_node)
endif()

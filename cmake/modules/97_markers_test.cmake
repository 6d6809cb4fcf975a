# Planner markers (issue 8, live part): the checker of test/ros/planner_markers.test, which
# checks the MarkerArrays planner_node publishes on /dtpp/markers (registered in
# 99_rostests.cmake). The record files are read with 90_ros's dtpp_record_check.
if(NOT TARGET dtpp_ros OR NOT CATKIN_ENABLE_TESTING)
  return()
endif()

add_executable(marker_checker EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/ros/marker_checker.cpp)
target_link_libraries(marker_checker dtpp_record_check dtpp_ros gtest)
add_dependencies(marker_checker ${PROJECT_NAME}_generate_messages_cpp)
add_dependencies(tests marker_checker)

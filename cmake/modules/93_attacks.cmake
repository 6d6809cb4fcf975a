# Issue 13 attack suite: rostests in test/attacks/ run three planner_nodes with a team key, the
# kinematic simulator and attack_node (an outsider on the multicast group: LCM's crash pair,
# fragment fuzz, forgeries of every type, replays, a flood) inside the private network namespace
# (launch_scripts/test.sh runs rostests through netns_run.sh), with fault_checker (92_faults)
# asserting that the team still decides exactly what dtpp_run decides.
if(NOT TARGET dtpp_ros OR NOT TARGET fault_checker OR NOT CATKIN_ENABLE_TESTING)
  message(STATUS "93_attacks: needs dtpp_ros and fault_checker (92_faults); skipped")
  return()
endif()

add_executable(attack_node EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/attacks/attack_node.cpp)
target_link_libraries(attack_node dtpp_ros)
add_dependencies(attack_node ${PROJECT_NAME}_generate_messages_cpp)
add_dependencies(tests attack_node)
# The attack rostests are registered in 99_rostests.cmake (the one list).

# Faults of the decentralized runtime (issue 6 item 5): in-process fault tests (robot death,
# rejoin, external tasks, state transfer, holdBackMoves) and the checker and fuzz node of the
# ROS-level fault rostests (killing a planner, rejoin, fuzzing every channel, tasks from
# scripts/task_generator.py), which 99_rostests.cmake registers.
# The runtime code itself lives in src/runtime (dtpp_runtime) and src/ros (dtpp_ros_planner).
if(NOT TARGET dtpp_runtime)
  message(WARNING "92_faults: needs the 80_runtime fragment; skipped")
  return()
endif()

dtpp_gtests(DIR test/faults LIBS dtpp_runtime)

if(NOT TARGET dtpp_ros OR NOT CATKIN_ENABLE_TESTING)
  return()
endif()

foreach(exe fault_checker fuzz_node)
  add_executable(${exe} EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/ros/${exe}.cpp)
  target_link_libraries(${exe} dtpp_ros gtest)
  add_dependencies(${exe} ${PROJECT_NAME}_generate_messages_cpp)
  add_dependencies(tests ${exe})
endforeach()
# The record reader and offline comparison shared with the other checkers (90_ros.cmake).
target_link_libraries(fault_checker dtpp_record_check)

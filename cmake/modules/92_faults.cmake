# Faults of the decentralized runtime (issue 6 item 5): in-process fault tests (robot death,
# rejoin, external tasks, state transfer, holdBackMoves) and the ROS-level fault rostests
# (killing a planner, rejoin, fuzzing every channel, tasks from scripts/task_generator.py).
# The runtime code itself lives in src/runtime (dtpp_runtime) and src/ros (dtpp_ros).
if(NOT TARGET dtpp_runtime)
  message(WARNING "92_faults: needs the 80_runtime fragment; skipped")
  return()
endif()

dtpp_gtests(DIR test/faults LIBS dtpp_runtime)

if(NOT TARGET dtpp_ros OR NOT CATKIN_ENABLE_TESTING)
  return()
endif()

find_package(rostest REQUIRED)
foreach(exe fault_checker fuzz_node)
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/test/ros/${exe}.cpp)
    message(WARNING "92_faults: test/ros/${exe}.cpp missing; rostests skipped")
    return()
  endif()
  add_executable(${exe} EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/ros/${exe}.cpp)
  target_link_libraries(${exe} dtpp_ros gtest)
  add_dependencies(${exe} ${PROJECT_NAME}_generate_messages_cpp)
  add_dependencies(tests ${exe})
endforeach()
# The record reader and offline comparison shared with the other checkers (90_ros.cmake).
target_link_libraries(fault_checker dtpp_record_check)

# 90_ros.cmake registers every test/ros/*.test with the planner, simulator and step_checker;
# ours also need the checker and the fuzz node (or are registered here when 90_ros did not).
file(GLOB fault_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/faults_*.test)
foreach(t ${fault_tests})
  get_filename_component(name ${t} NAME)
  set(target run_tests_${PROJECT_NAME}_rostest_test_ros_${name})
  # scripts/task_generator.py imports the generated Python messages.
  if(TARGET ${target})
    add_dependencies(${target} fault_checker fuzz_node ${PROJECT_NAME}_generate_messages_py)
  else()
    add_rostest(${t} DEPENDENCIES fault_checker fuzz_node step_checker planner_node
                kinematic_simulator_node ${PROJECT_NAME}_generate_messages_py)
  endif()
endforeach()

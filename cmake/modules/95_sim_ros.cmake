# Physics simulator node (issue 7, ROS part): simulator_node wraps PhysicsWorld (dtpp_sim) behind
# the robot interface of kinematic_simulator_node. src/ros/physics_simulator_node.cpp is compiled
# into dtpp_ros (90_ros.cmake globs src/ros); only simulator_node links dtpp_sim, so the other
# nodes do not pull in ODE and Ipopt.
if(NOT TARGET dtpp_ros OR NOT TARGET dtpp_sim)
  message(WARNING "95_sim_ros: needs the 50_sim and 90_ros fragments; skipped")
  return()
endif()

add_executable(simulator_node ${PROJECT_SOURCE_DIR}/src/nodes/simulator_main.cpp)
target_link_libraries(simulator_node dtpp_ros dtpp_sim)
add_dependencies(simulator_node ${PROJECT_NAME}_generate_messages_cpp)
install(TARGETS simulator_node RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  add_executable(physics_checker EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/ros/physics_checker.cpp)
  target_link_libraries(physics_checker dtpp_record_check dtpp_ros gtest)  # record_check: 90_ros
  add_dependencies(physics_checker ${PROJECT_NAME}_generate_messages_cpp)
  add_dependencies(tests physics_checker)
  # 90_ros.cmake registers every test/ros/*.test (with its own dependencies); add ours to it, or
  # register the test if it did not.
  set(physics_test_target run_tests_${PROJECT_NAME}_rostest_test_ros_segway_physics.test)
  if(TARGET ${physics_test_target})
    add_dependencies(${physics_test_target} physics_checker simulator_node)
  else()
    add_rostest(${PROJECT_SOURCE_DIR}/test/ros/segway_physics.test
                DEPENDENCIES physics_checker simulator_node planner_node)
  endif()
endif()

# ROS-free tests of the layer between the scenario and the physics (PhysicsBridge).
dtpp_gtests(DIR test/sim_ros LIBS dtpp_ros dtpp_sim)

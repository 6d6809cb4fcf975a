# Physics simulator node (issue 7, ROS part): simulator_node wraps PhysicsWorld (dtpp_sim) behind
# the robot interface of kinematic_simulator_node. Only simulator_node links dtpp_sim (ODE,
# Ipopt, NLopt); its test checker is registered in 99_rostests.cmake.
if(NOT TARGET dtpp_ros OR NOT TARGET dtpp_sim)
  message(WARNING "95_sim_ros: needs the 50_sim and 90_ros fragments; skipped")
  return()
endif()

dtpp_ros_library(NAME dtpp_ros_physics FILES physics_simulator_node physics_bridge
                 DEPS dtpp_runtime dtpp_sim dtpp_ros_conversions)
dtpp_ros_node(NAME simulator_node MAIN src/nodes/simulator_main.cpp LIBS dtpp_ros_physics)

if(CATKIN_ENABLE_TESTING)
  add_executable(physics_checker EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/ros/physics_checker.cpp)
  target_link_libraries(physics_checker dtpp_record_check dtpp_ros gtest)  # record_check: 90_ros
  add_dependencies(tests physics_checker)
endif()

# ROS-free tests of the layer between the scenario and the physics (PhysicsBridge).
dtpp_gtests(DIR test/sim_ros LIBS dtpp_ros_physics dtpp_ros_markers)

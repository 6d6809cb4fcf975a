# ROS layer: thin node wrappers over the runtime; the only targets that link roscpp. One library
# per node, each declaring what it links, so that a node pulls in only its own dependencies
# (planner_node: the runtime and scene markers, no OSMesa; simulator_node: ODE; snapshot_node:
# the renderer). Every src/ros/*.cpp belongs to exactly one library (checked in
# 99_rostests.cmake); the libraries of 95_sim_ros and 96_render_ros are declared there.

# dtpp_ros_library(NAME lib FILES stem... DEPS target...): a static library of src/ros/<stem>.cpp.
function(dtpp_ros_library)
  cmake_parse_arguments(ARG "" "NAME" "FILES;DEPS" ${ARGN})
  set(sources)
  foreach(stem ${ARG_FILES})
    list(APPEND sources ${PROJECT_SOURCE_DIR}/src/ros/${stem}.cpp)
  endforeach()
  add_library(${ARG_NAME} STATIC ${sources})
  target_include_directories(${ARG_NAME} PUBLIC ${PROJECT_SOURCE_DIR}/include ${catkin_INCLUDE_DIRS}
                             ${CATKIN_DEVEL_PREFIX}/include)
  target_link_libraries(${ARG_NAME} PUBLIC ${ARG_DEPS} ${catkin_LIBRARIES})
  add_dependencies(${ARG_NAME} ${PROJECT_NAME}_generate_messages_cpp)
  set_property(GLOBAL APPEND PROPERTY DTPP_ROS_LIBRARY_FILES ${ARG_FILES})
  set_property(GLOBAL APPEND PROPERTY DTPP_ROS_LIBRARIES ${ARG_NAME})
endfunction()

# dtpp_ros_node(NAME exe MAIN src/nodes/x_main.cpp LIBS target...): an installed node.
function(dtpp_ros_node)
  cmake_parse_arguments(ARG "" "NAME;MAIN" "LIBS" ${ARGN})
  add_executable(${ARG_NAME} ${PROJECT_SOURCE_DIR}/${ARG_MAIN})
  target_link_libraries(${ARG_NAME} ${ARG_LIBS})
  install(TARGETS ${ARG_NAME} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endfunction()

if(NOT TARGET dtpp_runtime OR NOT TARGET dtpp_scene)
  message(WARNING "90_ros: needs the 60_render and 80_runtime fragments; skipped")
  return()
endif()

# rviz markers of grid scenes (planner_node, the simulators, trace_player, snapshot_node).
dtpp_ros_library(NAME dtpp_ros_markers FILES scene_markers DEPS dtpp_scene dtpp_loop)
# Grid <-> ROS message conversions in the scenario's map frame (every node).
dtpp_ros_library(NAME dtpp_ros_conversions FILES conversions DEPS dtpp_model)
# ~wait_for_subscribers: the start handshake of planner_node and the kinematic simulator.
dtpp_ros_library(NAME dtpp_ros_handshake FILES subscriber_handshake)
dtpp_ros_library(NAME dtpp_ros_planner
                 FILES planner_node planner_params planner_watchdog robot_claim ros_robot_link
                 DEPS dtpp_runtime dtpp_ros_markers dtpp_ros_handshake dtpp_ros_conversions)
dtpp_ros_library(NAME dtpp_ros_kinematic FILES kinematic_simulator_node
                 DEPS dtpp_runtime dtpp_ros_markers dtpp_ros_handshake dtpp_ros_conversions)
dtpp_ros_node(NAME planner_node MAIN src/nodes/planner_main.cpp LIBS dtpp_ros_planner)
dtpp_ros_node(NAME kinematic_simulator_node MAIN src/nodes/kinematic_simulator_main.cpp
              LIBS dtpp_ros_kinematic)

# Tests and checkers link the whole ROS layer: dtpp_ros (filled in 99_rostests.cmake).
add_library(dtpp_ros INTERFACE)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # The step-record reader and offline comparison shared by every rostest checker
  # (step_checker here, fault_checker in 92_faults, physics_checker in 95_sim_ros).
  add_library(dtpp_record_check STATIC EXCLUDE_FROM_ALL
              ${PROJECT_SOURCE_DIR}/test/ros/record_check.cpp)
  target_include_directories(dtpp_record_check PUBLIC ${PROJECT_SOURCE_DIR}/test/ros)
  target_link_libraries(dtpp_record_check PUBLIC dtpp_loop gtest
                        PRIVATE nlohmann_json::nlohmann_json)
  add_executable(step_checker EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/test/ros/step_checker.cpp)
  target_link_libraries(step_checker dtpp_record_check dtpp_ros gtest)
  add_dependencies(tests step_checker)
  # The start handshake against a live master (test/ros/subscriber_handshake.test).
  add_executable(subscriber_handshake_test EXCLUDE_FROM_ALL
                 ${PROJECT_SOURCE_DIR}/test/ros/subscriber_handshake_test.cpp)
  target_link_libraries(subscriber_handshake_test dtpp_ros_handshake dtpp_record_check gtest)
  add_dependencies(tests subscriber_handshake_test)
  # Parameter defaults of planner_node against the core options structs (no ROS master).
  dtpp_gtests(DIR test/ros_params LIBS dtpp_ros_planner)
endif()

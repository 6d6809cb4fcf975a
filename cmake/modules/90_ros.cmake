# ROS layer: thin node wrappers over the runtime; the only targets that link roscpp.
dtpp_library(NAME dtpp_ros DIR src/ros DEPS dtpp_runtime dtpp_render ${catkin_LIBRARIES})
target_include_directories(dtpp_ros PUBLIC ${catkin_INCLUDE_DIRS} ${CATKIN_DEVEL_PREFIX}/include)
add_dependencies(dtpp_ros ${PROJECT_NAME}_generate_messages_cpp)

foreach(node planner_node kinematic_simulator_node)
  string(REPLACE "_node" "" main_name ${node})
  add_executable(${node} ${PROJECT_SOURCE_DIR}/src/nodes/${main_name}_main.cpp)
  target_link_libraries(${node} dtpp_ros)
  install(TARGETS ${node} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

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
  file(GLOB ros_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/*.test)
  foreach(t ${ros_tests})
    add_rostest(${t} DEPENDENCIES step_checker planner_node kinematic_simulator_node)
  endforeach()
endif()

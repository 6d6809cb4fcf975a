# The one list of rostests (test/{ros,attacks,ros_conventions}/*.test) with the executables each one runs, and the checks
# that tie the ROS layer together: every src/ros/*.cpp belongs to one library of
# dtpp_ros_library(), and dtpp_ros (tests and checkers) links them all. Runs last, after every
# fragment has defined its targets.
if(NOT TARGET dtpp_ros)
  return()
endif()

get_property(ros_files GLOBAL PROPERTY DTPP_ROS_LIBRARY_FILES)
file(GLOB ros_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/ros/*.cpp)
foreach(source ${ros_sources})
  get_filename_component(stem ${source} NAME_WE)
  if(NOT stem IN_LIST ros_files AND NOT DTPP_MODULES)
    message(FATAL_ERROR "src/ros/${stem}.cpp belongs to no ROS library: add it to a "
                        "dtpp_ros_library() in cmake/modules/90_ros.cmake (or 95/96)")
  endif()
endforeach()
get_property(ros_libraries GLOBAL PROPERTY DTPP_ROS_LIBRARIES)
target_link_libraries(dtpp_ros INTERFACE ${ros_libraries})

if(NOT CATKIN_ENABLE_TESTING)
  return()
endif()
find_package(rostest REQUIRED)

# dtpp_rostest(dir/file.test target...): registers test/dir/file.test; the targets are built first.
# A test whose targets do not exist (fragments left out with DTPP_MODULES) is skipped.
set(dtpp_rostests_listed)
macro(dtpp_rostest name)
  list(APPEND dtpp_rostests_listed ${name})
  set(missing)
  foreach(dep ${ARGN})
    if(NOT TARGET ${dep})
      list(APPEND missing ${dep})
    endif()
  endforeach()
  if(missing)
    message(STATUS "rostest ${name} skipped: no target ${missing}")
  else()
    add_rostest(${PROJECT_SOURCE_DIR}/test/${name} DEPENDENCIES ${ARGN})
  endif()
endmacro()

set(team planner_node kinematic_simulator_node)
set(py_msgs ${PROJECT_NAME}_generate_messages_py)  # scripts/*.py import the generated messages
dtpp_rostest(ros/turtlebot_decentralized.test ${team} step_checker)
dtpp_rostest(ros/three_robots_lossy.test ${team} step_checker)
dtpp_rostest(ros/value_hosting_off.test ${team} step_checker)
dtpp_rostest(ros/uncertain_goals_team.test ${team} step_checker)
dtpp_rostest(ros/faults_kill.test ${team} fault_checker)
dtpp_rostest(ros/faults_rejoin.test ${team} fault_checker)
dtpp_rostest(ros/faults_fuzz.test ${team} fault_checker fuzz_node)
dtpp_rostest(ros/faults_external_tasks.test ${team} fault_checker ${py_msgs})
dtpp_rostest(ros/faults_external_tasks_delayed.test ${team} fault_checker ${py_msgs})
dtpp_rostest(ros/planner_markers.test ${team} marker_checker)
dtpp_rostest(ros/segway_physics.test planner_node simulator_node physics_checker)
dtpp_rostest(ros/snapshot.test snapshot_node trace_player snapshot_checker)
dtpp_rostest(ros/subscriber_handshake.test subscriber_handshake_test)
# Issue 13 attack suite: keyed planners against an outsider on the multicast group (93_attacks).
set(attack attack_node fault_checker ${team})
foreach(name crash_pair flood forge fragment_fuzz replay replay_dead replay_rejoin)
  dtpp_rostest(attacks/attack_${name}.test ${attack})
endforeach()
# ROS conventions and rviz (98_ros_conventions).
dtpp_rostest(ros_conventions/rviz_screenshot.test ${team})
dtpp_rostest(ros_conventions/two_teams.test ${team} dtpp_run)
dtpp_rostest(ros_conventions/launch_finish.test ${team})

file(GLOB ros_tests CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/test
     ${PROJECT_SOURCE_DIR}/test/ros/*.test ${PROJECT_SOURCE_DIR}/test/attacks/*.test
     ${PROJECT_SOURCE_DIR}/test/ros_conventions/*.test)
foreach(name ${ros_tests})
  if(NOT name IN_LIST dtpp_rostests_listed)
    message(FATAL_ERROR "test/${name} is not in the rostest list of "
                        "cmake/modules/99_rostests.cmake: add dtpp_rostest(${name} <targets>)")
  endif()
endforeach()

# Shell tests: scripts whose JUnit result test/shell/junit_run.sh writes, so that
# `catkin_make run_tests` (test.sh) counts them with the rest.
#   team_by_hand  the README's hand-typed team in a named namespace (launch_scripts/netns_shell.sh)
#   downstream    a catkin package using dtpp from the devel and the install space
#   rosdep_keys   every package.xml key resolves offline on Debian 12 (rosdep/debian-bookworm.yaml)
#   code_size     no file in src/ over 500 lines, no function in src/ or include/ over 80
function(dtpp_shell_test name)
  cmake_parse_arguments(ARG "" "" "COMMAND;DEPENDENCIES" ${ARGN})
  set(xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/shell-${name}.xml)
  # catkin's run_tests.py runs every COMMAND argument as a command of its own: one string.
  string(REPLACE ";" " " command "${ARG_COMMAND}")
  catkin_run_tests_target(shell ${name} shell-${name}.xml
    COMMAND "bash ${PROJECT_SOURCE_DIR}/test/shell/junit_run.sh ${xml} ${name} ${command}"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DEPENDENCIES ${ARG_DEPENDENCIES})
endfunction()
get_filename_component(dtpp_workspace ${CATKIN_DEVEL_PREFIX} DIRECTORY)
dtpp_shell_test(team_by_hand
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/shell/team_by_hand.sh ${CATKIN_DEVEL_PREFIX}
  DEPENDENCIES planner_node kinematic_simulator_node step_checker)
dtpp_shell_test(downstream
  COMMAND bash ${PROJECT_SOURCE_DIR}/test/downstream/run_downstream_test.sh ${dtpp_workspace}
  DEPENDENCIES ${DTPP_EXPORTED_LIBRARIES} dtpp_policy)
dtpp_shell_test(rosdep_keys COMMAND bash ${PROJECT_SOURCE_DIR}/launch_scripts/rosdep_check.sh)
dtpp_shell_test(code_size COMMAND bash ${PROJECT_SOURCE_DIR}/test/shell/code_size_check.sh)

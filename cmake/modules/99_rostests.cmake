# The one list of rostests (test/ros/*.test) with the executables each one runs, and the checks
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

# dtpp_rostest(file.test target...): registers test/ros/file.test; the targets are built first.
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
    add_rostest(${PROJECT_SOURCE_DIR}/test/ros/${name} DEPENDENCIES ${ARGN})
  endif()
endmacro()

set(team planner_node kinematic_simulator_node)
set(py_msgs ${PROJECT_NAME}_generate_messages_py)  # scripts/*.py import the generated messages
dtpp_rostest(turtlebot_decentralized.test ${team} step_checker)
dtpp_rostest(three_robots_lossy.test ${team} step_checker)
dtpp_rostest(faults_kill.test ${team} fault_checker)
dtpp_rostest(faults_rejoin.test ${team} fault_checker)
dtpp_rostest(faults_fuzz.test ${team} fault_checker fuzz_node)
dtpp_rostest(faults_external_tasks.test ${team} fault_checker ${py_msgs})
dtpp_rostest(planner_markers.test ${team} marker_checker)
dtpp_rostest(segway_physics.test planner_node simulator_node physics_checker)
dtpp_rostest(snapshot.test snapshot_node trace_player snapshot_checker)

file(GLOB ros_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/test/ros/*.test)
foreach(t ${ros_tests})
  get_filename_component(name ${t} NAME)
  if(NOT name IN_LIST dtpp_rostests_listed)
    message(FATAL_ERROR "test/ros/${name} is not in the rostest list of "
                        "cmake/modules/99_rostests.cmake: add dtpp_rostest(${name} <targets>)")
  endif()
endforeach()

# Shell tests: scripts whose JUnit result test/shell/junit_run.sh writes, so that
# `catkin_make run_tests` (test.sh) counts them with the rest.
#   team_by_hand  the README's hand-typed team in a named namespace (launch_scripts/netns_shell.sh)
#   downstream    a catkin package using dtpp from the devel and the install space
#   rosdep_keys   every package.xml key resolves offline on Debian 12 (rosdep/debian-bookworm.yaml)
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

# ROS conventions and rviz (issue 14, items 3 and 4): the rviz launcher and the team supervisor
# (scripts), the robot models (urdf/), unit tests of the ROS names and occupancy grids, and the
# rostests of test/ros_conventions: rviz under Xvfb (screenshot pixels), two teams in two
# namespaces on one master (each reproduces dtpp_run; frames, odometry, grids, robot models) and a
# launch file run to its end (exit_when_done, bag).
if(NOT TARGET dtpp_ros)
  message(WARNING "98_ros_conventions: needs dtpp_ros from 90_ros.cmake; skipped")
  return()
endif()
catkin_install_python(PROGRAMS scripts/dtpp_rviz.py scripts/team_supervisor.py
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

dtpp_gtests(DIR test/ros_conventions LIBS dtpp_ros)

# Its rostests are registered in 99_rostests.cmake (the one list).

cmake_minimum_required(VERSION 3.16)
project(dtpp LANGUAGES C CXX)

# C++17, warnings on, asserts kept alive in optimized builds (tests rely on them).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g")
add_compile_options(-Wall -Wextra -Wpedantic)

option(DTPP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(DTPP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(catkin REQUIRED COMPONENTS
  roscpp rospy std_msgs std_srvs geometry_msgs nav_msgs visualization_msgs tf2 tf2_ros message_generation)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)

include(cmake/dtpp_functions.cmake)

# ROS messages (must come before catkin_package).
file(GLOB DTPP_MSG_FILES RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/msg CONFIGURE_DEPENDS msg/*.msg)
if(DTPP_MSG_FILES)
  add_message_files(FILES ${DTPP_MSG_FILES})
  generate_messages(DEPENDENCIES std_msgs geometry_msgs)
endif()

# Exported to downstream packages (find_package(catkin REQUIRED COMPONENTS dtpp)): the ROS-free
# core libraries, static, listed users first so that a static link resolves, and what their
# headers and code need: Eigen's headers and yaml-cpp (absolute path: a downstream package need
# not find yaml-cpp itself), and libpng (dtpp_model reads map_server PNG maps). test/downstream checks it against the devel and install spaces.
set(DTPP_EXPORTED_LIBRARIES dtpp_loop dtpp_allocation dtpp_local dtpp_model)
get_target_property(dtpp_yaml_cpp_location yaml-cpp LOCATION)
set(dtpp_yaml_cpp_LIBRARIES ${dtpp_yaml_cpp_location})
set(dtpp_eigen_INCLUDE_DIRS ${EIGEN3_INCLUDE_DIRS})
set(dtpp_png_LIBRARIES ${PNG_LIBRARIES})
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${DTPP_EXPORTED_LIBRARIES}
  CATKIN_DEPENDS roscpp rospy std_msgs std_srvs geometry_msgs nav_msgs visualization_msgs tf2 tf2_ros message_runtime
  DEPENDS dtpp_eigen dtpp_yaml_cpp dtpp_png)
catkin_install_python(PROGRAMS scripts/task_generator.py scripts/compare_records.py scripts/plot_trace.py scripts/plot_montecarlo.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/dtpp_records.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})  # imported by compare_records.py

# Each module owns one fragment in cmake/modules/ (NN_name.cmake, included in order), so that
# modules can be added without touching this file. Core modules link only Eigen and yaml-cpp.
# DTPP_MODULES (e.g. "10_model;20_allocation") restricts the build to some fragments.
set(DTPP_MODULES "" CACHE STRING "Module fragments to build (empty: all)")
file(GLOB DTPP_MODULE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/modules/*.cmake)
list(SORT DTPP_MODULE_FILES)
foreach(module_file ${DTPP_MODULE_FILES})
  get_filename_component(module_name ${module_file} NAME_WE)
  if(DTPP_MODULES AND NOT module_name IN_LIST DTPP_MODULES)
    continue()
  endif()
  include(${module_file})
endforeach()

install(DIRECTORY include/dtpp/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(TARGETS ${DTPP_EXPORTED_LIBRARIES} ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY scenarios launch_scripts rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

cmake_minimum_required(VERSION 3.16)
project(dynamic_gap LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ROS 1 layer (ros/, plugins/): all from Debian's ROS packages. nav_core is optional and
# looked up in plugins/CMakeLists.txt.
set(DYNAMIC_GAP_ROS_COMPONENTS roscpp sensor_msgs nav_msgs geometry_msgs visualization_msgs std_msgs
    tf2 tf2_ros dynamic_reconfigure xmlrpcpp diagnostic_msgs)
find_package(catkin REQUIRED COMPONENTS ${DYNAMIC_GAP_ROS_COMPONENTS})
catkin_python_setup()
generate_dynamic_reconfigure_options(cfg/DynamicGap.cfg)
# cfg/DynamicGap.cfg reads the parameter table: regenerate when the table changes too (the
# macro's command depends on the .cfg alone, so an incremental build kept a stale list of
# tunables and ros_test_reconfigure failed until a clean build).
add_custom_command(OUTPUT ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_INCLUDE_DESTINATION}/DynamicGapConfig.h APPEND
  DEPENDS ${PROJECT_SOURCE_DIR}/python/dynamic_gap/parameters.yaml
          ${PROJECT_SOURCE_DIR}/python/dynamic_gap/parameter_table.py)
catkin_package(CATKIN_DEPENDS ${DYNAMIC_GAP_ROS_COMPONENTS})

# sim_node (the simulator as a ROS node) and the launch files: `rosrun dynamic_gap sim_node`,
# `roslaunch dynamic_gap sim.launch` after sourcing install/setup.sh.
catkin_install_python(PROGRAMS nodes/sim_node nodes/move_base_goal DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch_configs DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# The ROS-free core (cpp/ has its own CMakeLists and builds alone too).
add_subdirectory(cpp)

# Python bindings: dynamic_gap._core, next to the pure-Python package (the same target as
# the pip wheel's, see python/CMakeLists.txt).
include(python/bindings/core_module.cmake)
set_target_properties(_core PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})
install(TARGETS _core LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})

# ROS 1: adapter library + dynamic_gap_node (ros/), the move_base plugin when nav_core is
# found (plugins/).
add_subdirectory(ros)
add_subdirectory(plugins)

if(CATKIN_ENABLE_TESTING)
  # gtests of the core (catkin_add_gtest inside).
  add_subdirectory(test/cpp)
  # catkin has no pytest macro: run pytest as a catkin test target, so `colcon test`
  # (ctest) executes it and collects its JUnit XML. If pytest does not write the XML,
  # catkin's run_tests.py reports a failure instead of silently passing.
  set(_pytest_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pytest-python.xml)
  catkin_run_tests_target(pytest python pytest-python.xml
    COMMAND "${Python3_EXECUTABLE} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/test/python -p no:cacheprovider --junitxml=${_pytest_xml}"
    DEPENDENCIES _core
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # ROS layer: adapter gtests (no master), the node's bad-input rostest, the plugin rostest
  # (a skipped result when nav_core is absent).
  add_subdirectory(test/ros_adapter)
  # sim_node alone (scripted command), then end-to-end: sim_node + dynamic_gap_node through a crossing.
  find_package(rostest REQUIRED)
  add_rostest(test/ros/sim_scripted.test DEPENDENCIES _core)
  add_rostest(test/ros/sim_crossing.test DEPENDENCIES _core dynamic_gap_node)
  add_rostest(test/ros/sim_intersection.test DEPENDENCIES _core dynamic_gap_node)
  # The topics sim.rviz shows are published while sim.launch runs.
  add_rostest(test/ros/sim_rviz_topics.test DEPENDENCIES _core dynamic_gap_node)
endif()

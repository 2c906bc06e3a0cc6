# Tests of the ROS layer. gtests of the adapter (catkin_add_gtest: no master needed), the
# node's bad-input and under-load rostests, and the plugin's rostest (or, without nav_core,
# a result file that reports it skipped, so the summary shows it as skipped, never passed).
find_package(GTest REQUIRED)
file(GLOB DYNAMIC_GAP_ROS_GTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.cpp)
foreach(src ${DYNAMIC_GAP_ROS_GTESTS})
  get_filename_component(name ${src} NAME_WE)
  catkin_add_gtest(ros_${name} ${src})
  target_link_libraries(ros_${name} dynamic_gap_ros GTest::gtest_main)
  target_include_directories(ros_${name} PRIVATE ${CMAKE_CURRENT_LIST_DIR}/../cpp)
endforeach()

find_package(rostest REQUIRED)
# dynamic_gap_node on bad input (test/ros/node_bad_input*). roslaunch finds a test node only
# among the package's installed executables, so the test script is installed with them.
# The same for the node under load (test/ros/node_under_load*) and its diagnostics.
catkin_install_python(PROGRAMS ${PROJECT_SOURCE_DIR}/test/ros/node_bad_input_test.py
                               ${PROJECT_SOURCE_DIR}/test/ros/node_under_load_test.py
                               ${PROJECT_SOURCE_DIR}/test/ros/node_diagnostics_test.py
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES ${PROJECT_SOURCE_DIR}/test/ros/robot_messages.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# (Paths from PROJECT_SOURCE_DIR, so the result is named after test/ros/node_bad_input.test.)
add_rostest(${PROJECT_SOURCE_DIR}/test/ros/node_bad_input.test DEPENDENCIES dynamic_gap_node)
add_rostest(${PROJECT_SOURCE_DIR}/test/ros/node_under_load.test DEPENDENCIES dynamic_gap_node)
# The planning cycle's timings on /diagnostics (test/ros/node_diagnostics*).
add_rostest(${PROJECT_SOURCE_DIR}/test/ros/node_diagnostics.test DEPENDENCIES dynamic_gap_node)

# The plugin through pluginlib and computeVelocityCommands on a recorded scan, when nav_core
# is present. Without it the test cannot run: a JUnit file with one skipped test (and the
# reason) takes its place, so the summary counts a skip, never a pass.
if(DYNAMIC_GAP_HAVE_NAV_CORE)
  # plugins/ found these in its own directory scope; their variables do not reach this one.
  find_package(nav_core REQUIRED)
  find_package(costmap_2d REQUIRED)
  find_package(pluginlib REQUIRED)
  # (with a real costmap_2d::Costmap2DROS for the costmap test)
  add_rostest_gtest(ros_plugin_load ${PROJECT_SOURCE_DIR}/test/ros/plugin_load.test
                    ${PROJECT_SOURCE_DIR}/test/ros/plugin_load_test.cpp)
  target_link_libraries(ros_plugin_load dynamic_gap_ros ${catkin_LIBRARIES} ${costmap_2d_LIBRARIES} ${pluginlib_LIBRARIES})
  target_include_directories(ros_plugin_load SYSTEM PRIVATE ${nav_core_INCLUDE_DIRS} ${costmap_2d_INCLUDE_DIRS}
                             ${pluginlib_INCLUDE_DIRS})
  add_dependencies(ros_plugin_load dynamic_gap_planner)
  # The plugin inside a real move_base on the simulator (launch_configs/sim/move_base_sim.launch),
  # when move_base is installed too: a crossing to the goal, and an unreachable goal that ends
  # in the recovery behaviours and an abort.
  find_package(move_base QUIET)
  if(move_base_FOUND)
    add_rostest(${PROJECT_SOURCE_DIR}/test/ros/move_base_crossing.test DEPENDENCIES _core dynamic_gap_planner)
    add_rostest(${PROJECT_SOURCE_DIR}/test/ros/move_base_sealed.test DEPENDENCIES _core dynamic_gap_planner)
  endif()
else()
  set(_skip_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rostest-plugin_load_skipped.xml)
  catkin_run_tests_target(rostest plugin_load_skipped rostest-plugin_load_skipped.xml
    COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/ros/plugin_load_skipped.py ${_skip_xml}")
endif()
if(NOT move_base_FOUND)
  set(_skip_xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/rostest-move_base_sim_skipped.xml)
  catkin_run_tests_target(rostest move_base_sim_skipped rostest-move_base_sim_skipped.xml
    COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/ros/plugin_load_skipped.py ${_skip_xml} move_base")
endif()

# The move_base plugin dynamic_gap/DynamicGapPlanner. Debian ships no nav_core (nor
# costmap_2d or move_base), so the target exists only when nav_core is found; everything
# else builds and tests without it.
find_package(nav_core QUIET)
if(NOT nav_core_FOUND)
  message(STATUS "dynamic_gap: nav_core not found: the move_base plugin (plugins/) is not built "
                 "and its rostest reports itself skipped")
  set(DYNAMIC_GAP_HAVE_NAV_CORE OFF PARENT_SCOPE)
  return()
endif()
set(DYNAMIC_GAP_HAVE_NAV_CORE ON PARENT_SCOPE)
find_package(pluginlib REQUIRED)
# The local costmap's cells are read (use_costmap): nav_core's interface brings costmap_2d.
find_package(costmap_2d REQUIRED)
add_library(dynamic_gap_planner SHARED dynamic_gap_planner.cpp)
target_include_directories(dynamic_gap_planner SYSTEM PRIVATE ${nav_core_INCLUDE_DIRS} ${costmap_2d_INCLUDE_DIRS}
                           ${pluginlib_INCLUDE_DIRS})
target_link_libraries(dynamic_gap_planner dynamic_gap_ros ${nav_core_LIBRARIES} ${costmap_2d_LIBRARIES}
                      ${pluginlib_LIBRARIES})
install(TARGETS dynamic_gap_planner LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(FILES dynamic_gap_plugin.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/plugins)

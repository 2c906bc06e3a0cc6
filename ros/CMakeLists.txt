# The ROS 1 layer (roscpp, tf2, dynamic_reconfigure from Debian): the adapter library that
# every ROS entry point shares, dynamic_gap_node, and dynamic_gap_parameters (the parameter
# table). Included by the top-level CMakeLists after catkin_package().
file(GLOB DYNAMIC_GAP_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynamic_gap_ros STATIC ${DYNAMIC_GAP_ROS_SOURCES})
target_include_directories(dynamic_gap_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(dynamic_gap_ros SYSTEM PUBLIC ${catkin_INCLUDE_DIRS})
target_link_libraries(dynamic_gap_ros PUBLIC dynamic_gap_core ${catkin_LIBRARIES})
target_compile_options(dynamic_gap_ros PRIVATE -Wall -Wextra)
# The move_base plugin is a shared library that links this one.
set_target_properties(dynamic_gap_ros PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_dependencies(dynamic_gap_ros ${PROJECT_NAME}_gencfg)

add_executable(dynamic_gap_node apps/dynamic_gap_node.cpp)
target_link_libraries(dynamic_gap_node dynamic_gap_ros)
add_executable(dynamic_gap_parameters apps/dynamic_gap_parameters.cpp)
target_link_libraries(dynamic_gap_parameters dynamic_gap_ros)
install(TARGETS dynamic_gap_node dynamic_gap_parameters RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

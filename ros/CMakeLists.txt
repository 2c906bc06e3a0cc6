# The ROS 1 layer (roscpp, tf2, dynamic_reconfigure from Debian): the adapter library that
# every ROS entry point shares, dynamic_gap_node, and dynamic_gap_parameters (the parameter
# table). Included by the top-level CMakeLists after catkin_package().
file(GLOB DYNAMIC_GAP_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# The parameter rows, the ROS layer's config structs and its loader come from the one
# parameter table (python/dynamic_gap/parameters.yaml), regenerated when it changes.
set(DYNAMIC_GAP_PARAMETER_TABLE ${PROJECT_SOURCE_DIR}/python/dynamic_gap/parameters.yaml)
set(DYNAMIC_GAP_PARAMETER_CODEGEN ${PROJECT_SOURCE_DIR}/python/dynamic_gap/parameter_codegen.py)
set(DYNAMIC_GAP_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(DYNAMIC_GAP_GENERATED
    ${DYNAMIC_GAP_GENERATED_DIR}/dynamic_gap_ros/core_parameter_rows.inc
    ${DYNAMIC_GAP_GENERATED_DIR}/dynamic_gap_ros/ros_layer_config.hpp
    ${DYNAMIC_GAP_GENERATED_DIR}/dynamic_gap_ros/ros_layer_loader.inc)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_command(
  OUTPUT ${DYNAMIC_GAP_GENERATED}
  COMMAND ${Python3_EXECUTABLE} ${DYNAMIC_GAP_PARAMETER_CODEGEN} --table ${DYNAMIC_GAP_PARAMETER_TABLE}
          --cpp ${DYNAMIC_GAP_GENERATED_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${DYNAMIC_GAP_GENERATED}
  DEPENDS ${DYNAMIC_GAP_PARAMETER_TABLE} ${DYNAMIC_GAP_PARAMETER_CODEGEN}
          ${PROJECT_SOURCE_DIR}/python/dynamic_gap/parameter_table.py
  COMMENT "dynamic_gap: C++ parameter rows from parameters.yaml")
add_custom_target(dynamic_gap_parameter_code DEPENDS ${DYNAMIC_GAP_GENERATED})

add_library(dynamic_gap_ros STATIC ${DYNAMIC_GAP_ROS_SOURCES} ${DYNAMIC_GAP_GENERATED})
add_dependencies(dynamic_gap_ros dynamic_gap_parameter_code)
target_include_directories(dynamic_gap_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${DYNAMIC_GAP_GENERATED_DIR})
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

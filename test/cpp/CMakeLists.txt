# gtests of the core, one file per module. Under catkin they go through catkin_add_gtest
# (so colcon test collects their XML); in a plain CMake build through gtest_discover_tests.
find_package(GTest REQUIRED)
if(COMMAND catkin_add_gtest)
  set(_dg_use_catkin ON)
else()
  include(GoogleTest)
endif()

file(GLOB DYNAMIC_GAP_GTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/test_*.cpp)
foreach(src ${DYNAMIC_GAP_GTESTS})
  get_filename_component(name ${src} NAME_WE)
  if(_dg_use_catkin)
    catkin_add_gtest(${name} ${src})
  else()
    add_executable(${name} ${src})
    gtest_discover_tests(${name})
  endif()
  # Our tests have no main(): gtest_main supplies it (catkin_add_gtest links gtest only).
  target_link_libraries(${name} dynamic_gap_core GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_LIST_DIR})
  # Recorded scenes (recorded_cycles.hpp reads them from the source tree).
  target_compile_definitions(${name} PRIVATE DYNAMIC_GAP_TEST_DATA="${CMAKE_CURRENT_LIST_DIR}/../data")
endforeach()

# Not a test: the recorded scene replayed for profilers (perf, heaptrack).
add_executable(replay_recorded_cycles ${CMAKE_CURRENT_LIST_DIR}/replay_recorded_cycles.cpp)
target_link_libraries(replay_recorded_cycles dynamic_gap_core)
target_include_directories(replay_recorded_cycles PRIVATE ${CMAKE_CURRENT_LIST_DIR})
target_compile_definitions(replay_recorded_cycles PRIVATE DYNAMIC_GAP_TEST_DATA="${CMAKE_CURRENT_LIST_DIR}/../data")

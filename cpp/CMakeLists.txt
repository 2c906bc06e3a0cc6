# The dynamic_gap core: C++17 + Eigen, no ROS. Built on its own with plain CMake
# (cmake -S cpp -B build && cmake --build build && ctest --test-dir build) or consumed by
# the package's top-level CMakeLists through add_subdirectory.
cmake_minimum_required(VERSION 3.16)
project(dynamic_gap_core LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

file(GLOB DYNAMIC_GAP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dynamic_gap_core STATIC ${DYNAMIC_GAP_CORE_SOURCES})
target_include_directories(dynamic_gap_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(dynamic_gap_core PUBLIC Eigen3::Eigen)
target_compile_features(dynamic_gap_core PUBLIC cxx_std_17)
set_target_properties(dynamic_gap_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(dynamic_gap_core PRIVATE -Wall -Wextra -Wpedantic)

# -march=native: the core compiled for the building machine's CPU (AVX2, FMA, ...). Off by
# default, as packagers expect: such a binary may not run on another CPU. PUBLIC, because Eigen's
# alignment of fixed-size types follows the instruction set: everything that links the core
# (the bindings, the ROS node, the plugin, the tests) must be compiled with the same flags.
option(DYNAMIC_GAP_NATIVE "Compile the core and its users for this machine's CPU (-march=native)" OFF)
if(DYNAMIC_GAP_NATIVE)
  target_compile_options(dynamic_gap_core PUBLIC -march=native)
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh). PUBLIC, so everything
# linking the core (the Python bindings, the gtests) is instrumented and linked alike. UBSan
# halts on the first error, so a run with undefined behaviour fails instead of printing.
option(DYNAMIC_GAP_SANITIZE "Build the core and its users with ASan + UBSan" OFF)
if(DYNAMIC_GAP_SANITIZE)
  target_compile_options(dynamic_gap_core PUBLIC
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(dynamic_gap_core PUBLIC -fsanitize=address,undefined)
endif()

# The gtests live in test/cpp; standalone builds run them with ctest.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  option(DYNAMIC_GAP_BUILD_TESTS "Build the core's gtests" ON)
  if(DYNAMIC_GAP_BUILD_TESTS)
    enable_testing()
    add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../test/cpp ${CMAKE_CURRENT_BINARY_DIR}/test)
  endif()
endif()

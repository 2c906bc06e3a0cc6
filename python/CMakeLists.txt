# The pip wheel's build (pyproject.toml points scikit-build-core here): the ROS-free core
# (../cpp, the same CMake as the catkin build) and dynamic_gap._core (bindings/core_module.cmake,
# shared with the top-level CMakeLists.txt), installed into the wheel's dynamic_gap/.
# The pure-Python package is copied into the wheel by scikit-build-core (wheel.packages).
cmake_minimum_required(VERSION 3.16)
project(dynamic_gap_wheel LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Eigen: the system's when it has one (libeigen3-dev, brew's eigen, -DEigen3_DIR=...), else
# the headers of PyPI's cmeel-eigen, a build requirement in pyproject.toml, so that
# `pip install .` needs no system package but a C++17 compiler. Looked up here, before
# ../cpp's own find_package(Eigen3), which then reuses the Eigen3_DIR found.
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import pathlib, sys; print(';'.join(str(p / 'cmeel.prefix') for p in map(pathlib.Path, sys.path) if (p / 'cmeel.prefix').is_dir()))"
    OUTPUT_VARIABLE DYNAMIC_GAP_CMEEL_PREFIXES OUTPUT_STRIP_TRAILING_WHITESPACE)
  find_package(Eigen3 3.3 QUIET NO_MODULE PATHS ${DYNAMIC_GAP_CMEEL_PREFIXES} NO_DEFAULT_PATH)
  if(NOT Eigen3_FOUND)
    message(FATAL_ERROR
      "dynamic_gap needs Eigen 3.3 or newer and found none: not the system's (Debian/Ubuntu: "
      "apt-get install libeigen3-dev; macOS: brew install eigen; or pass -DEigen3_DIR=<dir of "
      "Eigen3Config.cmake>) and not PyPI's cmeel-eigen (pip installs it in the isolated build "
      "environment; with --no-build-isolation run `pip install cmeel-eigen` first). "
      "Searched cmeel prefixes: '${DYNAMIC_GAP_CMEEL_PREFIXES}'")
  endif()
  message(STATUS "dynamic_gap: Eigen ${Eigen3_VERSION} from PyPI's cmeel-eigen (${Eigen3_DIR})")
else()
  message(STATUS "dynamic_gap: Eigen ${Eigen3_VERSION} from the system (${Eigen3_DIR})")
endif()

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../cpp ${CMAKE_CURRENT_BINARY_DIR}/cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/bindings/core_module.cmake)
install(TARGETS _core LIBRARY DESTINATION dynamic_gap)

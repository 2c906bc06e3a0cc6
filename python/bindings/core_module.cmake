# dynamic_gap._core, the pybind11 module of the core (one bind_<module>.cpp per core module),
# defined once for both builds: the catkin package (top-level CMakeLists.txt) and the pip
# wheel (python/CMakeLists.txt, via pyproject.toml). Each includes this file after
# add_subdirectory(cpp) and decides where the module is built and installed.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE FILEPATH "Python used by pybind11")
find_package(pybind11 CONFIG REQUIRED)
file(GLOB DYNAMIC_GAP_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
pybind11_add_module(_core MODULE ${DYNAMIC_GAP_BINDINGS})
target_link_libraries(_core PRIVATE dynamic_gap_core)

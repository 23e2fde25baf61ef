cmake_minimum_required(VERSION 3.22)
project(centric VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Object-centric robot programming")

option(CENTRIC_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CENTRIC_BUILD_BENCH "Build the benchmark programs" ON)
option(CENTRIC_BUILD_EXAMPLES "Build the examples" ON)
option(CENTRIC_BUILD_APPS "Build the centric command (needs CLI11, nlohmann-json, three.js in viewer/)" ON)
option(CENTRIC_SANITIZE_ADDRESS "Build with -fsanitize=address,undefined" OFF)
option(CENTRIC_SANITIZE_THREAD "Build with -fsanitize=thread" OFF)
option(CENTRIC_WERROR "Treat warnings as errors" ON)
option(CENTRIC_BUILD_PYTHON "Build the Python module when pybind11 and Python 3 are found" ON)

if(CENTRIC_SANITIZE_ADDRESS AND CENTRIC_SANITIZE_THREAD)
  message(FATAL_ERROR "CENTRIC_SANITIZE_ADDRESS and CENTRIC_SANITIZE_THREAD cannot be combined")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

include(cmake/CentricWarnings.cmake)
include(cmake/CentricSanitizers.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)  # a URDF's joint tree checked before urdfdom reads it (robot/)
find_package(fcl REQUIRED)  # collision geometry (planning/)
find_package(assimp REQUIRED)  # mesh files: STL, OBJ, DAE (world/)
find_package(Qhull REQUIRED)   # convex hulls of collision meshes (planning/)
# Joint-space path search (planning/). Found directly: Debian's omplConfig.cmake names the
# Boost development libraries, which libompl.so does not need to be linked against.
find_path(OMPL_INCLUDE_DIR ompl/config.h PATH_SUFFIXES ompl-1.6 ompl-1.5 REQUIRED)
find_library(OMPL_LIBRARY ompl REQUIRED)
find_package(mujoco REQUIRED)  # the physics-backed RobotControl (centric_physics)
include(GNUInstallDirs)

add_subdirectory(src)
if(CENTRIC_BUILD_APPS)
  add_subdirectory(apps)
endif()

if(CENTRIC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CENTRIC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CENTRIC_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# The Python module (python/): only when pybind11 is found; not under ThreadSanitizer (the
# interpreter is not instrumented). Under ASan its tests preload the sanitizer runtime.
if(CENTRIC_BUILD_PYTHON AND CENTRIC_BUILD_APPS AND NOT CENTRIC_SANITIZE_THREAD)
  include(python/CentricPython.cmake)
endif()

include(cmake/CentricInstall.cmake)

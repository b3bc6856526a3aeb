cmake_minimum_required(VERSION 3.25)
project(fourws VERSION 0.1.0 LANGUAGES CXX)

# fourws: planning, tracking and the explicit ICR maneuver algorithm for
# four-wheel-steer four-wheel-drive (4WS4WD) robots.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FOURWS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FOURWS_BUILD_BENCHMARKS "Build the Google Benchmark binaries" ON)
option(FOURWS_BUILD_CLI "Build the fourws command-line tool" ON)
option(FOURWS_BUILD_PYTHON "Build the Python bindings when pybind11 is found (docs/python.md)" ON)
# Shared libraries, so that a library's private dependencies (OMPL, Ipopt) stay private to it.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)

include(GNUInstallDirs)
include(cmake/FourwsDependencies.cmake)

# Warnings for project code only; third-party headers come in as -isystem
# through imported targets.
add_library(fourws_warnings INTERFACE)
target_compile_options(fourws_warnings INTERFACE -Wall -Wextra -Wpedantic)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Libraries, in dependency order (docs/architecture.md): core (Eigen) <- io, sim, tracking,
# maps <- planning (OMPL); config (robot YAML) <- eval (closed loop, suites) <- plan_and_track.
add_subdirectory(src)
foreach(sub src/io src/sim src/maps planners src/tracking src/config src/eval src/plan_and_track)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
if(FOURWS_BUILD_CLI)
  add_subdirectory(src/cli)
endif()
if(FOURWS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FOURWS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(examples)
if(FOURWS_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(cmake/FourwsInstall.cmake)

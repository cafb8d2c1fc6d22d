cmake_minimum_required(VERSION 3.22)
# C is enabled only because VTK (pulled in by PCL) looks for MPI::MPI_C.
project(sfnn_bench VERSION 0.1.0 LANGUAGES C CXX)

# Release with -O2 by default; never -march=native (Debian's libpcl is built without it and Eigen
# alignment must match, see DEPENDENCIES.md).
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "" FORCE)

option(BUILD_TESTING "Build the GoogleTest suites" ON)
option(BUILD_BENCHMARKS "Build the Google Benchmark programs under bench/" ON)
# libFuzzer programs in bin/fuzz/ (scripts/fuzz.sh configures clang 14 with the sanitizers).
option(SFNN_FUZZ "Build the fuzz targets of tests/fuzz/ as libFuzzer programs" OFF)

# The Python package sfnn_bench (src/python, python/): Debian's pybind11 against Debian's python3.
option(SFNN_PYTHON "Build the Python module sfnn_bench (pybind11)" ON)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SfnnHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(SFNN_PYTHON)
  # Debian's interpreter, not the first python3 on PATH: its packages (numpy, pandas, pytest) are
  # the ones scripts/setup.sh installs.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 REQUIRED COMPONENTS Interpreter Development)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "SFNN_PYTHON: pybind11 not found: install Debian's pybind11-dev "
                        "(scripts/setup.sh does), or configure with -DSFNN_PYTHON=OFF")
  endif()
endif()

add_subdirectory(src)

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(SFNN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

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

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SfnnHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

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

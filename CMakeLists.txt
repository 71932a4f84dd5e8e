# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(tapdyn VERSION 0.2.0 DESCRIPTION "Dynamical analysis of multibody (granular) flows" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A parent project (add_subdirectory, FetchContent) keeps its own build type and gets no tests.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TAPDYN_BUILD_TESTS "Build the Catch2 test suite (default: only when tapdyn is the top-level project)"
  ${PROJECT_IS_TOP_LEVEL})
option(TAPDYN_BUILD_BENCHMARKS "Build the benchmarks under scripts/bench" OFF)
option(TAPDYN_FUZZ "Build the libFuzzer targets fuzz_case and fuzz_flags (clang; preset fuzz)" OFF)

# Every dependency is a Debian 12 package (scripts/setup-deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL 2.7 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CGAL REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(tomlplusplus 3.3 REQUIRED)
find_package(OpenMP REQUIRED)
# MPI (Open MPI, optional): mpirun runs of sweeps and scans over ranks (docs/scaling.md).
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (the C++ bindings are deprecated)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  set(_tapdyn_mpi_default ON)
else()
  set(_tapdyn_mpi_default OFF)
endif()
option(TAPDYN_WITH_MPI "Distribute grid runs over MPI ranks (default: on when MPI is found)" ${_tapdyn_mpi_default})
if(TAPDYN_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "TAPDYN_WITH_MPI is ON but no MPI was found (Debian: libopenmpi-dev)")
endif()
message(STATUS "tapdyn: MPI ${TAPDYN_WITH_MPI}")
if(TAPDYN_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  include(Catch)
endif()

# Warnings for our own code only (dependencies come in as SYSTEM includes).
add_library(tapdyn_warnings INTERFACE)
add_library(tapdyn::warnings ALIAS tapdyn_warnings)
target_compile_options(tapdyn_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wold-style-cast -Wnon-virtual-dtor
  -Woverloaded-virtual -Wdouble-promotion -Wimplicit-fallthrough)

# Version and git hash for provenance headers.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  OUTPUT_VARIABLE TAPDYN_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT TAPDYN_GIT_HASH)
  set(TAPDYN_GIT_HASH "unknown")
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(TapdynModule)
include(TapdynPch)
add_subdirectory(lib)
add_subdirectory(tools)
include(TapdynPackage)
if(TAPDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TAPDYN_BUILD_BENCHMARKS)
  add_subdirectory(scripts/bench)
endif()
if(TAPDYN_FUZZ)
  add_subdirectory(fuzz)
endif()

# SPDX-License-Identifier: MIT
# A project that uses an installed tapdyn, as a C++ user would (tests/package/run_consumer.cmake).
cmake_minimum_required(VERSION 3.25)
project(tapdyn_consumer LANGUAGES CXX)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(tapdyn 0.2 REQUIRED COMPONENTS analysis maps usersys)
if(DEFINED TAPDYN_EXPECTED_VERSION AND NOT tapdyn_VERSION VERSION_EQUAL TAPDYN_EXPECTED_VERSION)
  message(FATAL_ERROR "found tapdyn ${tapdyn_VERSION} in ${tapdyn_DIR}; expected ${TAPDYN_EXPECTED_VERSION}")
endif()
add_executable(consumer main.cpp)
# The version the package file reports must be the one compiled into the installed header.
target_compile_definitions(consumer PRIVATE TAPDYN_PACKAGE_VERSION="${tapdyn_VERSION}")
target_link_libraries(consumer PRIVATE tapdyn::analysis tapdyn::maps tapdyn::usersys)

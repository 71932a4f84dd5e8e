# SPDX-License-Identifier: MIT
# A project that uses an installed tapdyn, as a C++ user would (tests/package/run_consumer.cmake).
cmake_minimum_required(VERSION 3.25)
project(tapdyn_consumer LANGUAGES CXX)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(tapdyn 0.2 REQUIRED COMPONENTS analysis maps)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tapdyn::analysis tapdyn::maps)

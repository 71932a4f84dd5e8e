# SPDX-License-Identifier: MIT
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/tapdyn/core/version.hpp @ONLY)

tapdyn_add_module(core
  SOURCES src/status.cpp src/number.cpp src/spec.cpp src/table.cpp src/progress.cpp src/gnuplot.cpp
          src/cli.cpp src/placement.cpp src/floor.cpp src/system.cpp src/runtime_system.cpp src/root.cpp src/units.cpp src/memory.cpp
  PUBLIC Eigen3::Eigen CLI11::CLI11
  PRIVATE GSL::gsl)
target_include_directories(tapdyn_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/tapdyn/core/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tapdyn/core COMPONENT development)
# TAPDYN_ASSERT is active unless NDEBUG (dev, ci and asan builds keep it on).

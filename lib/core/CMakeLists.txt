# SPDX-License-Identifier: MIT
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/tapdyn/core/version.hpp @ONLY)

add_library(tapdyn_core
  src/status.cpp
  src/number.cpp
  src/spec.cpp
  src/table.cpp
  src/progress.cpp
  src/gnuplot.cpp
  src/cli.cpp
  src/placement.cpp
  src/floor.cpp
  src/system.cpp
  src/root.cpp)
add_library(tapdyn::core ALIAS tapdyn_core)
target_compile_features(tapdyn_core PUBLIC cxx_std_20)
target_include_directories(tapdyn_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(tapdyn_core PUBLIC Eigen3::Eigen CLI11::CLI11 PRIVATE GSL::gsl tapdyn::warnings)
# TAPDYN_ASSERT is active unless NDEBUG (dev, ci and asan builds keep it on).

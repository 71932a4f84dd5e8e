# SPDX-License-Identifier: MIT
add_library(tapdyn_analysis
  src/validate.cpp
  src/periodic.cpp
  src/root.cpp
  src/correlation_dimension.cpp)
add_library(tapdyn::analysis ALIAS tapdyn_analysis)
target_include_directories(tapdyn_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_analysis PUBLIC tapdyn::core PRIVATE CGAL::CGAL tapdyn::warnings)

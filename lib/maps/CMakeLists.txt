# SPDX-License-Identifier: MIT
add_library(tapdyn_maps
  src/bouncing_ball.cpp
  src/catalogue.cpp
  src/tapped_ball.cpp)
add_library(tapdyn::maps ALIAS tapdyn_maps)
target_include_directories(tapdyn_maps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_maps PUBLIC tapdyn::core PRIVATE GSL::gsl tapdyn::warnings)

# SPDX-License-Identifier: MIT
add_library(tapdyn_bsr
  src/bsr.cpp
  src/output.cpp
  src/compare.cpp
  src/lagrangian.cpp
  src/lagrangian_closures.cpp)
add_library(tapdyn::bsr ALIAS tapdyn_bsr)
target_include_directories(tapdyn_bsr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_bsr
  PUBLIC tapdyn::core tapdyn::dem
  PRIVATE GSL::gsl tapdyn::warnings)

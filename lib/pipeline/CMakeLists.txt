# SPDX-License-Identifier: MIT
add_library(tapdyn_pipeline
  src/sweep.cpp
  src/plots.cpp
  src/runs.cpp
  src/continuation.cpp
  src/flow_sweep.cpp
  src/dimension.cpp
  src/flow_runs.cpp
  src/dem_sweep.cpp)
add_library(tapdyn::pipeline ALIAS tapdyn_pipeline)
target_include_directories(tapdyn_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_pipeline
  PUBLIC tapdyn::analysis tapdyn::maps tapdyn::flows tapdyn::dem tapdyn::core
  PRIVATE OpenMP::OpenMP_CXX tapdyn::warnings)

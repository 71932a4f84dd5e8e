# SPDX-License-Identifier: MIT
add_library(tapdyn_app
  src/sweep.cpp
  src/scan2d.cpp
  src/merge.cpp
  src/plots.cpp
  src/runs.cpp
  src/continuation.cpp
  src/flow_sweep.cpp
  src/dimension.cpp
  src/flow_runs.cpp
  src/systems.cpp)
add_library(tapdyn::app ALIAS tapdyn_app)
target_include_directories(tapdyn_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_app
  PUBLIC tapdyn::analysis tapdyn::maps tapdyn::flows tapdyn::core
  PRIVATE OpenMP::OpenMP_CXX tapdyn::warnings)

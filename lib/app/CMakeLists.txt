# SPDX-License-Identifier: MIT
tapdyn_add_module(app
  SOURCES src/sweep.cpp src/scan2d.cpp src/merge.cpp src/plots.cpp src/runs.cpp src/continuation.cpp
          src/flow_sweep.cpp src/dimension.cpp src/flow_runs.cpp src/systems.cpp src/dem_sweep.cpp
  PUBLIC tapdyn::analysis tapdyn::maps tapdyn::flows tapdyn::dem tapdyn::core
  PRIVATE OpenMP::OpenMP_CXX)

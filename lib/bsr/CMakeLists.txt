# SPDX-License-Identifier: MIT
tapdyn_add_module(bsr
  SOURCES src/scheme.cpp src/equilibrium.cpp src/run.cpp src/output.cpp src/compare.cpp src/lagrangian.cpp src/lagrangian_closures.cpp
  PUBLIC tapdyn::core tapdyn::dem
  PRIVATE GSL::gsl)

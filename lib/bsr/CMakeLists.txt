# SPDX-License-Identifier: MIT
tapdyn_add_module(bsr
  SOURCES src/bsr.cpp src/output.cpp src/budget.cpp src/compare.cpp src/lagrangian.cpp src/lagrangian_closures.cpp
  PUBLIC tapdyn::core tapdyn::dem
  PRIVATE GSL::gsl)

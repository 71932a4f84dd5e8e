# SPDX-License-Identifier: MIT
tapdyn_add_module(bsr
  SOURCES src/scheme.cpp src/equilibrium.cpp src/run.cpp src/lagrangian.cpp src/lagrangian_closures.cpp
  PUBLIC tapdyn::core
  PRIVATE GSL::gsl)

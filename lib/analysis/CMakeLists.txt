# SPDX-License-Identifier: MIT
tapdyn_add_module(analysis
  SOURCES src/validate.cpp src/periodic.cpp src/continuation.cpp src/correlation_dimension.cpp
  PUBLIC tapdyn::core
  PRIVATE CGAL::CGAL)

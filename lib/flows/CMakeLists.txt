# SPDX-License-Identifier: MIT
tapdyn_add_module(flows
  SOURCES src/validate.cpp src/catalogue.cpp src/plane.cpp src/sections.cpp
  PUBLIC tapdyn::core tapdyn::analysis Boost::headers)

# SPDX-License-Identifier: MIT
tapdyn_add_module(flows
  SOURCES src/validate.cpp src/brent.cpp src/catalogue.cpp
  PUBLIC tapdyn::core Boost::headers)

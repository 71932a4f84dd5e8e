# SPDX-License-Identifier: MIT
tapdyn_add_module(maps
  SOURCES src/bouncing_ball.cpp src/catalogue.cpp
  PUBLIC tapdyn::core)

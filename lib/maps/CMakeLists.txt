# SPDX-License-Identifier: MIT
tapdyn_add_module(maps
  SOURCES src/bouncing_ball.cpp src/catalogue.cpp src/tapped_ball.cpp
  PUBLIC tapdyn::core)

# SPDX-License-Identifier: MIT
tapdyn_add_module(dem
  SOURCES src/column.cpp src/run.cpp src/sections.cpp src/case.cpp
  PUBLIC tapdyn::core
  PRIVATE tomlplusplus::tomlplusplus)

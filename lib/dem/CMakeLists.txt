# SPDX-License-Identifier: MIT
add_library(tapdyn_dem
  src/floor.cpp
  src/column.cpp
  src/run.cpp
  src/sections.cpp
  src/case.cpp
  src/output.cpp)
add_library(tapdyn::dem ALIAS tapdyn_dem)
target_include_directories(tapdyn_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_dem
  PUBLIC tapdyn::core
  PRIVATE tomlplusplus::tomlplusplus tapdyn::warnings)

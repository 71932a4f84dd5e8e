# SPDX-License-Identifier: MIT
add_library(tapdyn_flows
  src/validate.cpp
  src/brent.cpp
  src/catalogue.cpp)
add_library(tapdyn::flows ALIAS tapdyn_flows)
target_include_directories(tapdyn_flows PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_flows PUBLIC tapdyn::core Boost::headers PRIVATE tapdyn::warnings)

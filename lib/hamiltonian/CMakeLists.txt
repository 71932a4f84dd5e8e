# SPDX-License-Identifier: MIT
add_library(tapdyn_hamiltonian
  src/systems.cpp
  src/coefficients.cpp
  src/configurations.cpp
  src/run.cpp)
add_library(tapdyn::hamiltonian ALIAS tapdyn_hamiltonian)
target_include_directories(tapdyn_hamiltonian PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_hamiltonian
  PUBLIC tapdyn::core Boost::headers
  PRIVATE OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus tapdyn::warnings)

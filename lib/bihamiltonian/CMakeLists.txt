# SPDX-License-Identifier: MIT
add_library(tapdyn_bihamiltonian
  src/poisson.cpp
  src/checks.cpp
  src/toda.cpp
  src/calogero_moser.cpp
  src/kdv.cpp
  src/canonical.cpp
  src/bsr_elastic.cpp
  src/catalogue.cpp)
add_library(tapdyn::bihamiltonian ALIAS tapdyn_bihamiltonian)
target_include_directories(tapdyn_bihamiltonian PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_bihamiltonian
  PUBLIC tapdyn::core tapdyn::hamiltonian Eigen3::Eigen
  PRIVATE GSL::gsl tapdyn::warnings)

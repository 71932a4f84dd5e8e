# SPDX-License-Identifier: MIT
tapdyn_add_module(bihamiltonian
  SOURCES src/poisson.cpp src/checks.cpp src/toda.cpp src/calogero_moser.cpp src/kdv.cpp src/canonical.cpp
          src/bsr_elastic.cpp src/catalogue.cpp
  PUBLIC tapdyn::core tapdyn::hamiltonian Eigen3::Eigen
  PRIVATE GSL::gsl)

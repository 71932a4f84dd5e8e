# SPDX-License-Identifier: MIT
tapdyn_add_module(hamiltonian
  SOURCES src/systems.cpp src/coefficients.cpp src/configurations.cpp src/schemes.cpp src/case.cpp
          src/run.cpp src/invariants.cpp
  PUBLIC tapdyn::core Boost::headers
  PRIVATE OpenMP::OpenMP_CXX tomlplusplus::tomlplusplus)

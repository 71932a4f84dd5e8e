# SPDX-License-Identifier: MIT
add_executable(tapdyn
  main.cpp
  systems.cpp
  orbit.cpp
  sweep.cpp
  lyapunov.cpp
  scan2d.cpp
  merge.cpp
  hamiltonian.cpp
  invariants.cpp)
target_link_libraries(tapdyn PRIVATE tapdyn::pipeline GSL::gsl tapdyn::warnings)
target_link_libraries(tapdyn PRIVATE tapdyn::hamiltonian)
install(TARGETS tapdyn RUNTIME DESTINATION bin)

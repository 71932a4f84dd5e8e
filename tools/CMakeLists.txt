# SPDX-License-Identifier: MIT
add_executable(tapdyn
  main.cpp
  systems.cpp
  orbit.cpp
  sweep.cpp
  lyapunov.cpp
  scan2d.cpp
  merge.cpp
  periodic.cpp
  continue.cpp
  dem.cpp
  fit.cpp
  bsr.cpp
  compare.cpp
  hamiltonian.cpp
  invariants.cpp
  poincare.cpp
  dimension.cpp
  bihamiltonian.cpp
  system_file.cpp
  validate.cpp)
target_link_libraries(tapdyn PRIVATE tapdyn::app tapdyn::bihamiltonian tapdyn::flows tapdyn::usersys GSL::gsl tapdyn::warnings)
tapdyn_precompile(tapdyn)
install(TARGETS tapdyn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

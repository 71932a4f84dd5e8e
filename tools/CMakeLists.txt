# SPDX-License-Identifier: MIT
# Every subcommand (each registers itself) and the registry; main.cpp apart, so the flag fuzzer
# (fuzz/, TAPDYN_FUZZ) links the same subcommands.
set(TAPDYN_SUBCOMMAND_SOURCES
  registry.cpp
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
  flags.cpp
  system_file.cpp
  validate.cpp)
list(TRANSFORM TAPDYN_SUBCOMMAND_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(TAPDYN_SUBCOMMAND_SOURCES ${TAPDYN_SUBCOMMAND_SOURCES} PARENT_SCOPE)
add_executable(tapdyn main.cpp ${TAPDYN_SUBCOMMAND_SOURCES})
target_link_libraries(tapdyn PRIVATE tapdyn::app tapdyn::bihamiltonian tapdyn::flows tapdyn::usersys GSL::gsl tapdyn::warnings)
tapdyn_precompile(tapdyn)
install(TARGETS tapdyn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

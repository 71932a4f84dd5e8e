# SPDX-License-Identifier: MIT
tapdyn_add_module(app
  SOURCES src/sweep.cpp src/scan2d.cpp src/merge.cpp src/plots.cpp src/runs.cpp src/continuation.cpp
          src/flow_sweep.cpp src/dimension.cpp src/flow_runs.cpp src/systems.cpp src/dem_sweep.cpp
          src/mpi_engine.cpp src/dem_run.cpp src/bsr_run.cpp src/compare.cpp src/hamiltonian.cpp
          src/fit.cpp src/fit_run.cpp src/validate.cpp src/command.cpp src/sweep_command.cpp src/lyapunov_command.cpp
          src/dimension_command.cpp src/bsr_budget.cpp
  PUBLIC tapdyn::analysis tapdyn::maps tapdyn::flows tapdyn::dem tapdyn::bsr tapdyn::hamiltonian tapdyn::core
  PRIVATE OpenMP::OpenMP_CXX GSL::gsl)
if(TAPDYN_WITH_MPI)
  target_link_libraries(tapdyn_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(tapdyn_app PRIVATE TAPDYN_WITH_MPI)
endif()

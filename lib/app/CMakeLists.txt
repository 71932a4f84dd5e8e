# SPDX-License-Identifier: MIT
tapdyn_add_module(app
  SOURCES src/sweep.cpp src/scan2d.cpp src/merge.cpp src/plots.cpp src/runs.cpp src/continuation.cpp
          src/flow_sweep.cpp src/dimension.cpp src/flow_runs.cpp src/systems.cpp src/dem_sweep.cpp
          src/mpi_engine.cpp src/fit.cpp src/fit_run.cpp src/validate.cpp
  PUBLIC tapdyn::analysis tapdyn::maps tapdyn::flows tapdyn::dem tapdyn::core
  PRIVATE OpenMP::OpenMP_CXX GSL::gsl)
if(TAPDYN_WITH_MPI)
  target_link_libraries(tapdyn_app PRIVATE MPI::MPI_CXX)
  target_compile_definitions(tapdyn_app PRIVATE TAPDYN_WITH_MPI)
endif()

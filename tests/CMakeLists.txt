# SPDX-License-Identifier: MIT
# One test executable per module; each Catch2 tag ([unit], [conformance], [physics],
# hidden [.slow]) is registered as its own CTest label, with disjoint tags so no case runs twice.
add_library(tapdyn_test_main OBJECT support/main.cpp)
target_link_libraries(tapdyn_test_main PUBLIC Catch2::Catch2 GSL::gsl)
target_include_directories(tapdyn_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

function(tapdyn_add_tests module)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(target tapdyn_${module}_tests)
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE tapdyn_test_main ${ARG_LIBS} tapdyn::warnings)
  # Register only the tiers that the sources use (an empty tier makes catch_discover_tests
  # warn "contains no tests!" on every build).
  set(tags "")
  foreach(src ${ARG_SOURCES})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${src})
    file(READ ${src} text)
    string(APPEND tags "${text}")
  endforeach()
  foreach(tier unit conformance physics)
    string(FIND "${tags}" "[${tier}]" at)
    if(at GREATER -1)
      catch_discover_tests(${target} TEST_SPEC "[${tier}]" TEST_PREFIX "${module}.${tier}."
        PROPERTIES LABELS ${tier})
    endif()
  endforeach()
  string(FIND "${tags}" "[.slow]" at)
  if(at GREATER -1)
    catch_discover_tests(${target} TEST_SPEC "[slow]" TEST_PREFIX "${module}.slow."
      PROPERTIES LABELS slow)
  endif()
endfunction()

tapdyn_add_tests(core
  SOURCES core/number_test.cpp core/spec_test.cpp core/table_test.cpp core/wrap_test.cpp
          core/placement_test.cpp core/floor_test.cpp core/units_test.cpp
  LIBS tapdyn::core)
tapdyn_add_tests(maps
  SOURCES maps/conformance_test.cpp maps/catalogue_test.cpp maps/com_map_test.cpp
          maps/bouncing_ball_test.cpp maps/maps_test.cpp maps/tapped_ball_test.cpp
  LIBS tapdyn::maps GSL::gsl)
tapdyn_add_tests(analysis
  SOURCES analysis/lyapunov_test.cpp analysis/orbit_test.cpp analysis/continuation_test.cpp
          analysis/periodic_test.cpp analysis/sequence_period_test.cpp analysis/correlation_dimension_test.cpp
  LIBS tapdyn::analysis tapdyn::maps GSL::gsl)
# Peer comparisons run external codes; a missing peer makes the test print "SKIPPED:".
add_executable(tapdyn_peer_tests analysis/auto_peer_test.cpp)
target_link_libraries(tapdyn_peer_tests PRIVATE tapdyn_test_main tapdyn::analysis tapdyn::maps GSL::gsl tapdyn::warnings)
target_compile_definitions(tapdyn_peer_tests PRIVATE TAPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(tapdyn_peer_tests TEST_SPEC "[peer]" TEST_PREFIX "analysis.peer."
  PROPERTIES LABELS peer SKIP_REGULAR_EXPRESSION "SKIPPED:")
add_executable(tapdyn_flows_peer_tests flows/scipy_peer_test.cpp)
target_link_libraries(tapdyn_flows_peer_tests PRIVATE tapdyn_test_main tapdyn::flows tapdyn::warnings)
target_compile_definitions(tapdyn_flows_peer_tests PRIVATE TAPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TAPDYN_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
catch_discover_tests(tapdyn_flows_peer_tests TEST_SPEC "[peer]" TEST_PREFIX "flows.peer."
  PROPERTIES LABELS peer SKIP_REGULAR_EXPRESSION "SKIPPED:")
tapdyn_add_tests(app
  SOURCES app/sweep_test.cpp app/scan2d_test.cpp app/merge_test.cpp app/column_map_test.cpp app/compare_test.cpp
          app/fit_test.cpp app/validate_test.cpp
  LIBS tapdyn::app)
target_compile_definitions(tapdyn_app_tests PRIVATE
  TAPDYN_EXE="$<TARGET_FILE:tapdyn>"
  TAPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tapdyn_app_tests tapdyn)
tapdyn_add_tests(tools
  SOURCES tools/cli_test.cpp tools/golden_test.cpp tools/hamiltonian_cli_test.cpp tools/bsr_cli_test.cpp
          tools/flows_cli_test.cpp tools/usersys_cli_test.cpp tools/output_set_cli_test.cpp tools/fit_cli_test.cpp
          tools/dem_cli_test.cpp tools/harden_cli_test.cpp
          tools/robustness_test.cpp
  LIBS tapdyn::core)
target_compile_definitions(tapdyn_tools_tests PRIVATE
  TAPDYN_EXE="$<TARGET_FILE:tapdyn>"
  TAPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tapdyn_tools_tests tapdyn)
tapdyn_add_tests(dem
  SOURCES dem/contact_test.cpp dem/column_test.cpp dem/case_test.cpp dem/sections_test.cpp
  LIBS tapdyn::dem tapdyn::core)
target_compile_definitions(tapdyn_dem_tests PRIVATE TAPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
tapdyn_add_tests(hamiltonian
  SOURCES hamiltonian/systems_test.cpp hamiltonian/schemes_test.cpp hamiltonian/structure_test.cpp
          hamiltonian/physics_test.cpp hamiltonian/case_test.cpp
  LIBS tapdyn::hamiltonian OpenMP::OpenMP_CXX)
tapdyn_add_tests(bsr
  SOURCES bsr/bsr_test.cpp bsr/equilibrium_test.cpp bsr/lagrangian_test.cpp
  LIBS tapdyn::bsr tapdyn::core)
tapdyn_add_tests(flows
  SOURCES flows/systems_test.cpp flows/poincare_test.cpp flows/lyapunov_test.cpp
          flows/catalogue_test.cpp
  LIBS tapdyn::flows tapdyn::analysis tapdyn::maps)
tapdyn_add_tests(bihamiltonian
  SOURCES bihamiltonian/poisson_test.cpp bihamiltonian/toda_test.cpp bihamiltonian/calogero_moser_test.cpp
          bihamiltonian/kdv_test.cpp bihamiltonian/canonical_test.cpp bihamiltonian/bsr_elastic_test.cpp
          bihamiltonian/cli_test.cpp
  LIBS tapdyn::bihamiltonian tapdyn::hamiltonian tapdyn::core)
target_compile_definitions(tapdyn_bihamiltonian_tests PRIVATE
  TAPDYN_EXE="$<TARGET_FILE:tapdyn>"
  TAPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(tapdyn_bihamiltonian_tests tapdyn)

# The CMake package: a consumer project built against a `cmake --install` prefix (no rebuild of
# tapdyn; needs the libraries built, as after `cmake --build`).
add_test(NAME package.consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
    -DVERSION=${PROJECT_VERSION} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_consumer.cmake)
set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 240)

# MPI runs (mpirun -np 1..4 oversubscribed, kill and --resume): prints "SKIPPED:" without mpirun.
if(TAPDYN_WITH_MPI)
  add_test(NAME tools.mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_test.sh $<TARGET_FILE:tapdyn>)
  set_tests_properties(tools.mpi PROPERTIES LABELS tools SKIP_REGULAR_EXPRESSION "SKIPPED:" TIMEOUT 300
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

tapdyn_add_tests(usersys
  SOURCES usersys/usersys_test.cpp usersys/agreement_test.cpp
  LIBS tapdyn::usersys tapdyn::analysis tapdyn::maps tapdyn::flows GSL::gsl)
target_compile_definitions(tapdyn_usersys_tests PRIVATE TAPDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TAPDYN_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")

# SPDX-License-Identifier: MIT
# Benchmarks (TAPDYN_BUILD_BENCHMARKS=ON; `cmake --preset bench`). Driven by scripts/bench.sh.

# The hand-written com-map sweep that `tapdyn sweep` is timed against. It uses no tapdyn
# code (std::to_chars directly), so it stays an independent baseline; it gets the same
# compile flags as tapdyn (same build type, no -march, GCC's default -ffp-contract).
add_executable(com_map_baseline com_map_baseline.cpp)
target_compile_features(com_map_baseline PRIVATE cxx_std_20)
target_link_libraries(com_map_baseline PRIVATE tapdyn::warnings)

# Google Benchmark micro-benchmarks: one map step, one orbit, one Lyapunov step.
find_package(benchmark 1.7 REQUIRED)
add_executable(tapdyn_micro_bench micro_bench.cpp)
target_link_libraries(tapdyn_micro_bench PRIVATE tapdyn::analysis tapdyn::maps benchmark::benchmark_main
                                                 tapdyn::warnings)

# Point-vortex interaction sum against a hand-written loop, and time per step (docs/performance.md).
add_executable(hamiltonian_bench hamiltonian_bench.cpp)
target_link_libraries(hamiltonian_bench PRIVATE tapdyn::hamiltonian OpenMP::OpenMP_CXX tapdyn::warnings)

# Lorenz section crossings/s, one-step section images and the Lorenz spectrum, driven from
# lib/flows directly; peers in scripts/peers (scipy_lorenz.py, xppaut-lorenz.sh); scripts/bench-flows.sh.
add_executable(flows_bench flows_bench.cpp)
target_link_libraries(flows_bench PRIVATE tapdyn::flows tapdyn::warnings)

# User systems (issue 17): built-in against compiled and interpreted equation files.
add_executable(usersys_bench usersys_bench.cpp)
target_link_libraries(usersys_bench PRIVATE tapdyn::usersys tapdyn::analysis tapdyn::maps tapdyn::flows tapdyn::warnings)

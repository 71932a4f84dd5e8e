# SPDX-License-Identifier: MIT
# libFuzzer targets (docs/testing.md, "Fuzzing"): clang only, the whole project built with
# -fsanitize=fuzzer-no-link,address,undefined by the `fuzz` preset so coverage reaches the readers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TAPDYN_FUZZ needs clang (cmake --preset fuzz; Debian package clang)")
endif()

# The case-file readers: DEM (dem, bsr, compare) and Hamiltonian (hamiltonian, invariants).
add_executable(fuzz_case fuzz_case.cpp)
target_link_libraries(fuzz_case PRIVATE tapdyn::dem tapdyn::hamiltonian tapdyn::warnings)
target_link_options(fuzz_case PRIVATE -fsanitize=fuzzer)

# The flag parser: every registered subcommand's CLI11 app, parsed, never run.
add_executable(fuzz_flags fuzz_flags.cpp ${TAPDYN_SUBCOMMAND_SOURCES})
target_include_directories(fuzz_flags PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(fuzz_flags PRIVATE tapdyn::app tapdyn::dem tapdyn::bsr tapdyn::hamiltonian
  tapdyn::bihamiltonian tapdyn::flows tapdyn::usersys GSL::gsl tapdyn::warnings)
target_link_options(fuzz_flags PRIVATE -fsanitize=fuzzer)

# Bounded runs in the slow tier, seeded from data/cases (fuzz_case) and fuzz/flags_seeds.
if(TAPDYN_BUILD_TESTS)
  set(_seconds 60)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus_case ${CMAKE_CURRENT_BINARY_DIR}/corpus_flags)
  add_test(NAME fuzz.slow.case
    COMMAND fuzz_case -max_total_time=${_seconds} -timeout=10 -rss_limit_mb=4096
            ${CMAKE_CURRENT_BINARY_DIR}/corpus_case ${PROJECT_SOURCE_DIR}/data/cases)
  add_test(NAME fuzz.slow.flags
    COMMAND fuzz_flags -max_total_time=${_seconds} -timeout=10 -rss_limit_mb=4096
            ${CMAKE_CURRENT_BINARY_DIR}/corpus_flags ${CMAKE_CURRENT_SOURCE_DIR}/flags_seeds)
  set_tests_properties(fuzz.slow.case fuzz.slow.flags PROPERTIES LABELS slow TIMEOUT 300
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()

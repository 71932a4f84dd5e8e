# SPDX-License-Identifier: MIT
# Precompiled third-party headers for the translation units that parse them all: the tool
# (every tools/*.cpp parses CLI11, Eigen and, through the flow catalogue, Boost.Odeint). Not yet
# for the tests: one PCH shared by every test executable (REUSE_FROM) is invalid for the ones
# built with -fopenmp (Eigen reads _OPENMP), which -Winvalid-pch with -Werror turns into an error,
# and a PCH per executable costs about what it saves; measure before adding it. Measured on tools/sweep.cpp (docs/performance.md, "Build time"):
# 23.7 s of CPU (user + sys) without, 13.9 s with the header precompiled once (25 s).
#
# Default: ON for a plain build (a fresh machine, scripts/demo.sh and test.sh), OFF under a
# compiler launcher such as ccache, which cannot cache a translation unit that uses a PCH
# unless its sloppiness allows it; the shared ccache then serves instead.
include_guard(GLOBAL)
if(CMAKE_CXX_COMPILER_LAUNCHER OR DEFINED ENV{CMAKE_CXX_COMPILER_LAUNCHER})
  set(_tapdyn_pch_default OFF)
else()
  set(_tapdyn_pch_default ON)
endif()
option(TAPDYN_PRECOMPILED_HEADERS
  "Precompile Eigen, CLI11 and Boost.Odeint for the tool's translation units"
  ${_tapdyn_pch_default})

# tapdyn_precompile(<target> [TESTS] [REUSE_FROM <target>])
function(tapdyn_precompile target)
  cmake_parse_arguments(ARG "TESTS" "REUSE_FROM" "" ${ARGN})
  if(NOT TAPDYN_PRECOMPILED_HEADERS)
    return()
  endif()
  if(ARG_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${ARG_REUSE_FROM})
    return()
  endif()
  # <utility> first: Boost 1.74's odeint uses std::pair without including it.
  set(headers <utility> <algorithm> <functional> <memory> <optional> <string> <variant> <vector>
    <Eigen/Dense> <CLI/CLI.hpp> <boost/numeric/odeint.hpp>)
  if(ARG_TESTS)
    list(APPEND headers <catch2/catch.hpp>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()

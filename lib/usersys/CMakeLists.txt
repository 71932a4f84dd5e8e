# SPDX-License-Identifier: MIT
# User-defined maps and flows (issue 17): equation files, GiNaC derivatives, generated code.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
add_library(tapdyn_usersys
  src/expression.cpp
  src/equation_file.cpp
  src/derivatives.cpp
  src/model.cpp
  src/user_system.cpp)
add_library(tapdyn::usersys ALIAS tapdyn_usersys)
target_include_directories(tapdyn_usersys PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tapdyn_usersys PUBLIC tapdyn::core
  PRIVATE PkgConfig::GINAC tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS} tapdyn::warnings)

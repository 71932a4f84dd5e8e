# SPDX-License-Identifier: MIT
# User-defined maps and flows (issue 17): equation files, GiNaC derivatives, generated code.
# Installed and exported like every module; the package's config finds GiNaC again through
# pkg-config (cmake/tapdynConfig.cmake.in), since the static library needs it at link time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac>=1.8)
tapdyn_add_module(usersys
  SOURCES src/expression.cpp src/equation_file.cpp src/derivatives.cpp src/model.cpp src/user_system.cpp
  PUBLIC tapdyn::core
  PRIVATE PkgConfig::GINAC tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS})

# SPDX-License-Identifier: MIT
# Installs the export set of every module added with tapdyn_add_module(), with tapdynConfig.cmake
# and its version file, so that an installed prefix serves
#   find_package(tapdyn 0.2 REQUIRED)
#   target_link_libraries(app PRIVATE tapdyn::analysis)
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TAPDYN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/tapdyn CACHE STRING
  "Where tapdynConfig.cmake is installed, relative to the prefix")
get_property(TAPDYN_MODULE_LIST GLOBAL PROPERTY TAPDYN_MODULES)
list(JOIN TAPDYN_MODULE_LIST " " TAPDYN_MODULE_LIST)

install(EXPORT tapdynTargets NAMESPACE tapdyn:: DESTINATION ${TAPDYN_INSTALL_CMAKEDIR}
  COMPONENT development)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/tapdynConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tapdynConfig.cmake
  INSTALL_DESTINATION ${TAPDYN_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the interface, so 0.2 accepts 0.2.* only; from 1.0 on,
# SameMajorVersion is the promise.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tapdynConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tapdynConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/tapdynConfigVersion.cmake
  DESTINATION ${TAPDYN_INSTALL_CMAKEDIR} COMPONENT development)

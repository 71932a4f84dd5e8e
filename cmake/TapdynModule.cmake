# SPDX-License-Identifier: MIT
# tapdyn_add_module(<name> SOURCES ... [PUBLIC deps...] [PRIVATE deps...])
#
# One call per module under lib/: builds the library tapdyn_<name> from SOURCES, gives it the
# alias tapdyn::<name> (the same name a consumer sees after find_package(tapdyn)), puts
# lib/<name>/include on its public include path, and installs the library, its include/ tree
# and its entry in the export set tapdynTargets (component "development").
# tapdyn::warnings is added privately and kept out of the export (it is a build-time option).
include_guard(GLOBAL)
include(GNUInstallDirs)

function(tapdyn_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "tapdyn_add_module(${name}): no SOURCES")
  endif()
  set(target tapdyn_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(tapdyn::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target}
    PUBLIC ${ARG_PUBLIC}
    PRIVATE ${ARG_PRIVATE} $<BUILD_INTERFACE:tapdyn::warnings>)
  install(TARGETS ${target} EXPORT tapdynTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT development)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
  set_property(GLOBAL APPEND PROPERTY TAPDYN_MODULES ${name})
endfunction()

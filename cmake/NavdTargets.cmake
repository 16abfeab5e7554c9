# navd_library(<target> EXPORT <name> [INTERFACE] [LOCAL] SOURCES ... PUBLIC ... PRIVATE ...)
# A library of one layer: headers included as "<folder>/<file>.h" from the
# source tree while building and from include/navd once installed, the alias
# navd::<name>, and a place in the navd export set (unless LOCAL: a library
# whose imported dependencies the package config does not recreate).
function(navd_library target)
  cmake_parse_arguments(L "INTERFACE;LOCAL" "EXPORT" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(L_INTERFACE)
    add_library(${target} INTERFACE)
    set(_scope INTERFACE)
  else()
    add_library(${target} STATIC ${L_SOURCES})
    set(_scope PUBLIC)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_link_libraries(${target} PRIVATE ${L_PRIVATE})
  endif()
  target_include_directories(${target} ${_scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/navd>)
  target_link_libraries(${target} ${_scope} ${L_PUBLIC})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${L_EXPORT})
  add_library(navd::${L_EXPORT} ALIAS ${target})
  if(NOT L_LOCAL)
    install(TARGETS ${target} EXPORT navdTargets
            ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  endif()
endfunction()

# navd_headers(<folder>...): installs each folder's headers under include/navd.
function(navd_headers)
  foreach(_d ${ARGN})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_d}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/navd/${_d}
            COMPONENT dev FILES_MATCHING PATTERN "*.h")
  endforeach()
endfunction()

# navconfig: TOML config files to FilterConfig, with errors a user can act on.
file(GLOB NAVCONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(navconfig STATIC ${NAVCONFIG_SOURCES})
target_include_directories(navconfig PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(navconfig PUBLIC navfilter navdrivers PRIVATE tomlplusplus::tomlplusplus)
install(FILES navd.toml DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/navd)

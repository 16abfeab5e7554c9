# navd::config: TOML config files to NavdConfig, with errors a user can act on.
file(GLOB NAVCONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
navd_library(navconfig EXPORT config SOURCES ${NAVCONFIG_SOURCES}
  PUBLIC navfilter navdrivers PRIVATE tomlplusplus::tomlplusplus)
install(FILES navd.toml DESTINATION ${CMAKE_INSTALL_SYSCONFDIR}/navd)

# navd::config: TOML config files to NavdConfig, with errors a user can act on.
file(GLOB NAVCONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
navd_library(navconfig EXPORT config SOURCES ${NAVCONFIG_SOURCES}
  PUBLIC navfilter navdrivers PRIVATE tomlplusplus::tomlplusplus)
# The reference config is the service's config file, /etc/navd/navd.toml
# under the prefix /usr (FULL: GNUInstallDirs maps that prefix's etc to /etc).
install(FILES navd.toml DESTINATION ${CMAKE_INSTALL_FULL_SYSCONFDIR}/navd)

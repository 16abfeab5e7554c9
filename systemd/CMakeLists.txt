# navd as a systemd service: the unit (its paths the build's install
# directories), the system user (sysusers.d), the recording directory
# (tmpfiles.d). The config file the unit names is installed by config/.
# docs/daemon.md, section "systemd".
set(NAVD_SBIN_DIR ${CMAKE_INSTALL_FULL_SBINDIR})
set(NAVD_CONFIG_FILE ${CMAKE_INSTALL_FULL_SYSCONFDIR}/navd/navd.toml)
configure_file(navd.service.in ${CMAKE_CURRENT_BINARY_DIR}/navd.service @ONLY)

# systemd's own search paths under the prefix (not LIBDIR: on Debian that
# carries the multiarch triplet, where systemd does not look).
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/navd.service DESTINATION lib/systemd/system)
install(FILES navd.sysusers DESTINATION lib/sysusers.d RENAME navd.conf)
install(FILES navd.tmpfiles DESTINATION lib/tmpfiles.d RENAME navd.conf)

# The Debian package of navd (`cpack -G DEB` in the build tree): what a vehicle
# installs. Only the runtime component (navd, navtool, the unit, the
# sysusers and tmpfiles entries, /etc/navd/navd.toml, the magnetic models);
# the headers, libraries and CMake package of the `dev` component stay out.
# Build it from a tree configured with the default prefix /usr (the unit and
# the config path are the build's install directories).
# Installing (and so packaging) takes what is built rather than building
# `all` first, which here is some 400 tests: build navd and navtool, then
# `cmake --install` or `cpack -G DEB`.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
set(CPACK_PACKAGE_NAME navd)
set(CPACK_PACKAGE_VENDOR "navd")
set(CPACK_PACKAGE_CONTACT "navd maintainers <navd@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "real-time navigation daemon: IMU, GPS and fluxgate fused by an iterated EKF")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
# One package of the runtime component: the project's install run for that
# component alone (CPACK_COMPONENTS_ALL does not restrict a monolithic package).
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};navd;runtime;/")
# The binaries without their debug information (navtool: 130 MB with it).
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "systemd")
# postinst: create the user and the recording directory, add the GPIO group
# where there is one, tell systemd about the unit. /etc/navd/navd.toml is a
# conffile: an upgrade keeps the vehicle's edits.
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/postinst ${PROJECT_BINARY_DIR}/debian/postinst @ONLY)
file(WRITE ${PROJECT_BINARY_DIR}/debian/conffiles "${CMAKE_INSTALL_FULL_SYSCONFDIR}/navd/navd.toml\n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_BINARY_DIR}/debian/postinst ${PROJECT_BINARY_DIR}/debian/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)

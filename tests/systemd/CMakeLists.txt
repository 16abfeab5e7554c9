# navd's systemd unit, sysusers and tmpfiles entries as `cmake --install`
# stages them (label unit), and the Debian package (label package: cpack
# takes a minute). They run programs, not link navd: only its headers' root.
navd_add_test(test_systemd LABEL unit SOURCES systemd_test.cpp)
navd_add_test(test_package LABEL package TIMEOUT 600 SOURCES package_test.cpp)
foreach(_t test_systemd test_package)
  target_include_directories(${_t} PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(${_t} navd navtool)
endforeach()

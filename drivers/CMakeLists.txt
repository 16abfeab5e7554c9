# navd::drivers: the sensors' decoders (raw transport records to timestamped
# samples in physical units), the calibration polynomials, the GPS protocols
# and the navlog recording. No threads, no OS: core types and geodesy only.
# navtransport: what touches the OS (termios serial, libmodbus RTU/TCP,
# SocketCAN, libgpiod v1.6 edge events), each producing RawRecords
# (raw_record.h), and the devices built on them (the GPS receiver's serial
# driver). Not exported: its pkg-config dependencies stay with the programs.
file(GLOB NAVDRIVERS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gps/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/imu/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mag/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/navlog/*.cpp)
set(_devices ${CMAKE_CURRENT_SOURCE_DIR}/gps/gps_serial_driver.cpp)
list(REMOVE_ITEM NAVDRIVERS_SOURCES ${_devices})
navd_library(navdrivers EXPORT drivers SOURCES ${NAVDRIVERS_SOURCES}
  PUBLIC navcore navgeodesy PRIVATE ZLIB::ZLIB tomlplusplus::tomlplusplus)

if(NAVD_TRANSPORTS)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET libmodbus)
  pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET libgpiod)
  file(GLOB NAVTRANSPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/transport/*.cpp)
  navd_library(navtransport EXPORT transport LOCAL SOURCES ${NAVTRANSPORT_SOURCES} ${_devices}
    PUBLIC navdrivers PkgConfig::LIBMODBUS PkgConfig::LIBGPIOD)
endif()

# navdrivers: the sensors' decoders (raw transport records to timestamped
# samples in physical units), the calibration polynomials, the GPS protocols
# and the navlog recording. No threads; the OS appears only in navtransport.
# navtransport: the transports (termios serial, libmodbus RTU/TCP, SocketCAN,
# libgpiod v1.6 edge events), each producing RawRecords (raw_record.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET libmodbus)
pkg_check_modules(LIBGPIOD REQUIRED IMPORTED_TARGET libgpiod)
find_package(ZLIB REQUIRED)

file(GLOB NAVDRIVERS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gps/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/imu/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mag/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/navlog/*.cpp)
add_library(navdrivers STATIC ${NAVDRIVERS_SOURCES})
target_include_directories(navdrivers PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(navdrivers PUBLIC navfilter PRIVATE ZLIB::ZLIB tomlplusplus::tomlplusplus)

file(GLOB NAVTRANSPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/transport/*.cpp)
add_library(navtransport STATIC ${NAVTRANSPORT_SOURCES})
target_include_directories(navtransport PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(navtransport PUBLIC navdrivers PkgConfig::LIBMODBUS PkgConfig::LIBGPIOD)

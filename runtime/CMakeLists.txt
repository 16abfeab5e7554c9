# navd::runtime: the wiring that navtool and navd share: the sensor set
# (streams to decoders, the calibration), the magnetic reference from the
# config, the one feeding loop (arrival order, thermal rule, output grid) and
# the solution and NIS writers.
file(GLOB NAVRUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
navd_library(navruntime EXPORT runtime SOURCES ${NAVRUNTIME_SOURCES} PUBLIC navfilter navdrivers navconfig navio)
target_compile_definitions(navruntime PRIVATE NAVD_MAGNETIC_DIR_INSTALL="${NAVD_MAGNETIC_DIR_INSTALL}")

# navd::filter: the pure estimation library. Eigen and GeographicLib only: no
# threads, clocks, sockets, files or printing.
file(GLOB NAVFILTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
navd_library(navfilter EXPORT filter SOURCES ${NAVFILTER_SOURCES}
  PUBLIC navcore navgeodesy Eigen3::Eigen GeographicLib::GeographicLib)

# navfilter: the pure estimation library. Eigen and GeographicLib only.
file(GLOB NAVFILTER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(navfilter STATIC ${NAVFILTER_SOURCES})
target_include_directories(navfilter PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(navfilter PUBLIC Eigen3::Eigen GeographicLib::GeographicLib)
target_compile_definitions(navfilter PUBLIC
  NAVD_MAGNETIC_DIR_BUILD="${NAVD_MAGNETIC_DIR_BUILD}"
  NAVD_MAGNETIC_DIR_INSTALL="${NAVD_MAGNETIC_DIR_INSTALL}")

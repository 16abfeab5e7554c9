cmake_minimum_required(VERSION 3.25)
project(navd VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Werror)
# RelWithDebInfo defaults to -O2; the filter's small fixed-size Eigen kernels
# gain noticeably from -O3 and from the machine's vector units being allowed.
string(REPLACE "-O2" "-O3" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
target_include_directories(GeographicLib::GeographicLib INTERFACE ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(GeographicLib::GeographicLib INTERFACE ${GeographicLib_LIBRARIES})

# The magnetic models navd ships; the build tree uses them in place, an
# installed navd from its data directory.
set(NAVD_MAGNETIC_DIR_BUILD "${CMAKE_SOURCE_DIR}/data/magnetic")
set(NAVD_MAGNETIC_DIR_INSTALL "${CMAKE_INSTALL_FULL_DATADIR}/navd/magnetic")
install(FILES data/magnetic/wmm2025.wmm data/magnetic/wmm2025.wmm.cof
        DESTINATION ${CMAKE_INSTALL_DATADIR}/navd/magnetic)

add_subdirectory(filter)
add_subdirectory(config)
add_subdirectory(drivers)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

option(NAVD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)
if(NAVD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

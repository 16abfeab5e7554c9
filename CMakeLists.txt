cmake_minimum_required(VERSION 3.25)
project(navd VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Tests, benchmarks and -Werror are for navd's own development: on by default
# only when navd is the top-level project, not when another project adds it.
option(NAVD_ALL "Build everything; OFF builds only the filter (navd::core, navd::geodesy, navd::filter)" ON)
option(NAVD_TRANSPORTS "The OS transports (termios, libmodbus, SocketCAN, libgpiod) and the programs" ON)
option(NAVD_TESTS "Build the tests (ctest)" ${PROJECT_IS_TOP_LEVEL})
option(NAVD_BENCHMARKS "Build the Google Benchmark programs in bench/" ${PROJECT_IS_TOP_LEVEL})
option(NAVD_WERROR "Warnings are errors" ${PROJECT_IS_TOP_LEVEL})
set(NAVD_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread (empty: none)")
# libFuzzer targets (tests/fuzz, docs/reliability.md): needs clang; the
# libraries get the fuzzer's coverage instrumentation and ASan + UBSan, and
# any undefined behaviour aborts so that the fuzzer sees it as a crash.
option(NAVD_FUZZ "Build the libFuzzer targets of tests/fuzz (CMAKE_CXX_COMPILER=clang++)" OFF)

add_compile_options(-Wall -Wextra -Wshadow)
if(NAVD_WERROR)
  add_compile_options(-Werror)
endif()
if(NAVD_SANITIZE)
  # GCC's flow analysis under the sanitizers' instrumentation reports
  # maybe-uninitialized in libstdc++'s own headers (<regex>); a warning, not
  # an error, there.
  add_compile_options(-fsanitize=${NAVD_SANITIZE} -fno-omit-frame-pointer -Wno-error=maybe-uninitialized)
  add_link_options(-fsanitize=${NAVD_SANITIZE})
endif()
if(NAVD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NAVD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# RelWithDebInfo defaults to -O2; the filter's small fixed-size Eigen kernels
# gain noticeably from -O3 and from the machine's vector units being allowed.
string(REPLACE "-O2" "-O3" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

# navd is a system daemon: installed, it lives in /usr/sbin with its config in
# /etc/navd (GNUInstallDirs maps the prefix /usr to /etc), as the systemd
# unit and the Debian package expect. Everything installed without a
# component is the runtime component; headers and libraries are `dev`.
if(PROJECT_IS_TOP_LEVEL AND CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX /usr CACHE PATH "Install prefix" FORCE)
endif()
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)
include(GNUInstallDirs)
include(cmake/NavdTargets.cmake)
include(cmake/NavdGeographicLib.cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The magnetic models navd ships: installed to its data directory, and copied
# into the build tree's share/navd, where the build tree's programs find them
# as an installed navd finds its own (runtime/magnetic_setup.h).
set(NAVD_DATA_DIR_BUILD "${PROJECT_BINARY_DIR}/share/navd")
set(NAVD_MAGNETIC_DIR_INSTALL "${CMAKE_INSTALL_FULL_DATADIR}/navd/magnetic")
foreach(_f wmm2025.wmm wmm2025.wmm.cof)
  configure_file(data/magnetic/${_f} ${NAVD_DATA_DIR_BUILD}/magnetic/${_f} COPYONLY)
endforeach()
install(FILES data/magnetic/wmm2025.wmm data/magnetic/wmm2025.wmm.cof
        DESTINATION ${CMAKE_INSTALL_DATADIR}/navd/magnetic)

# Layers, each linking only those below it (docs/architecture.md).
add_subdirectory(core)
add_subdirectory(geodesy)
add_subdirectory(filter)
set(_navd_headers core geodesy filter)
if(NAVD_ALL)
  find_package(tomlplusplus REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(ZLIB REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)  # navtool mon reads navd's JSON datagrams
  add_subdirectory(drivers)
  add_subdirectory(config)
  add_subdirectory(io)
  add_subdirectory(runtime)
  list(APPEND _navd_headers drivers config io runtime)
  if(NAVD_TRANSPORTS)
    add_subdirectory(daemon)
    add_subdirectory(tools)
    add_subdirectory(systemd)
  endif()
endif()
navd_headers(${_navd_headers})

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/navdConfig.cmake.in ${PROJECT_BINARY_DIR}/navdConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/navd)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/navdConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(EXPORT navdTargets NAMESPACE navd:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/navd COMPONENT dev)
install(FILES ${PROJECT_BINARY_DIR}/navdConfig.cmake ${PROJECT_BINARY_DIR}/navdConfigVersion.cmake
              cmake/NavdGeographicLib.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/navd COMPONENT dev)

if(NAVD_ALL AND NAVD_TRANSPORTS)
  include(cmake/NavdPackage.cmake)
endif()

if(NAVD_TESTS AND NAVD_ALL AND NAVD_TRANSPORTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(NAVD_FUZZ AND NAVD_ALL)
  add_subdirectory(tests/fuzz)
endif()
if(NAVD_BENCHMARKS AND NAVD_ALL AND NAVD_TRANSPORTS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# navdaemon: the daemon's pieces (threads, queues, publishing, systemd
# notification); navd: the program. The daemon links the runtime layer and the
# transports, never tools/.
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
file(GLOB NAVDAEMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM NAVDAEMON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(navdaemon STATIC ${NAVDAEMON_SOURCES})
target_link_libraries(navdaemon PUBLIC navruntime navtransport PkgConfig::LIBSYSTEMD Threads::Threads
                      PRIVATE CLI11::CLI11)
target_compile_definitions(navdaemon PRIVATE NAVD_VERSION="${PROJECT_VERSION}")

add_executable(navd main.cpp)
target_link_libraries(navd PRIVATE navdaemon)
install(TARGETS navd DESTINATION ${CMAKE_INSTALL_SBINDIR})

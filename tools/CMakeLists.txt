# navio: the CSV formats of docs/formats.md (and the KF-GINS text formats).
# navsim: trajectories and sensor models of `navtool sim`.
# navpost: the post-processing runner and evaluator behind `navtool run/eval`.
# navtool: the command, one file per subcommand in tools/navtool/.
file(GLOB NAVIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(navio STATIC ${NAVIO_SOURCES})
target_include_directories(navio PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(navio PUBLIC navfilter)

file(GLOB NAVSIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(navsim STATIC ${NAVSIM_SOURCES})
target_include_directories(navsim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(navsim PUBLIC navfilter navio navconfig)
file(GLOB NAVSIM_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/scenarios/*.toml)
target_compile_definitions(navsim PRIVATE NAVSIM_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/sim/scenarios")
set_source_files_properties(sim/builtin_scenarios.cpp PROPERTIES OBJECT_DEPENDS "${NAVSIM_SCENARIOS}")

file(GLOB NAVPOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/post/*.cpp)
add_library(navpost STATIC ${NAVPOST_SOURCES})
target_include_directories(navpost PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(navpost PUBLIC navfilter navio navconfig navdrivers)

file(GLOB NAVTOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/navtool/*.cpp)
add_executable(navtool ${NAVTOOL_SOURCES})
target_link_libraries(navtool PRIVATE navsim navpost navdrivers CLI11::CLI11)
install(TARGETS navtool DESTINATION ${CMAKE_INSTALL_BINDIR})

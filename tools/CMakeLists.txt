# navsim: trajectories and sensor models of `navtool sim`.
# navpost: the evaluation against truth and its plot behind `navtool eval`.
# navmon: the view and listener of `navtool mon`.
# navreplay: `navtool replay`, a recording played onto ptys, Modbus servers
# and CAN (hardware in the loop).
# navcal: the off-line calibration procedures behind `navtool cal`.
# navobs: the observability analysis behind `navtool obs`.
# navallan: the Allan analysis behind `navtool allan`.
# navstudy: the calibration study behind `navtool study`.
# navtool: the command, one file per subcommand in tools/navtool/.
file(GLOB NAVSIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(navsim STATIC ${NAVSIM_SOURCES})
target_link_libraries(navsim PUBLIC navfilter navio navconfig navruntime nlohmann_json::nlohmann_json)
file(GLOB NAVSIM_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/scenarios/*.toml)
target_compile_definitions(navsim PRIVATE NAVSIM_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/sim/scenarios")
set_source_files_properties(sim/builtin_scenarios.cpp PROPERTIES OBJECT_DEPENDS "${NAVSIM_SCENARIOS}")

file(GLOB NAVCAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cal/*.cpp)
add_library(navcal STATIC ${NAVCAL_SOURCES})
target_link_libraries(navcal PUBLIC navfilter navio navdrivers navruntime navpost)

file(GLOB NAVPOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/post/*.cpp)
add_library(navpost STATIC ${NAVPOST_SOURCES})
target_link_libraries(navpost PUBLIC navfilter navio)

file(GLOB NAVOBS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/obs/*.cpp)
add_library(navobs STATIC ${NAVOBS_SOURCES})
target_link_libraries(navobs PUBLIC navfilter navruntime navpost)

file(GLOB NAVSTUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/study/*.cpp)
add_library(navstudy STATIC ${NAVSTUDY_SOURCES})
target_link_libraries(navstudy PUBLIC navsim navcal navpost navruntime)

file(GLOB NAVALLAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/allan/*.cpp)
add_library(navallan STATIC ${NAVALLAN_SOURCES})
target_link_libraries(navallan PUBLIC navio navpost)

file(GLOB NAVMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mon/*.cpp)
add_library(navmon STATIC ${NAVMON_SOURCES})
target_link_libraries(navmon PUBLIC navconfig navio nlohmann_json::nlohmann_json)

file(GLOB NAVREPLAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/replay/*.cpp)
add_library(navreplay STATIC ${NAVREPLAY_SOURCES})
target_link_libraries(navreplay PUBLIC navruntime navtransport)

file(GLOB NAVTOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/navtool/*.cpp)
add_executable(navtool ${NAVTOOL_SOURCES})
target_link_libraries(navtool PRIVATE navstudy navsim navobs navcal navpost navallan navreplay navmon navruntime navdrivers CLI11::CLI11)
install(TARGETS navtool DESTINATION ${CMAKE_INSTALL_BINDIR})

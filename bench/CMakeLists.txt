# Every bench/bench_*.cpp is a Google Benchmark program (scripts/bench runs
# them all; docs/performance.md). navbench holds the shared filter fixture.
add_library(navbench STATIC ${CMAKE_CURRENT_SOURCE_DIR}/filter_fixture.cpp)
target_link_libraries(navbench PUBLIC navfilter)
target_include_directories(navbench PUBLIC ${CMAKE_SOURCE_DIR})

file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_b ${_benches})
  get_filename_component(_n ${_b} NAME_WE)
  add_executable(${_n} ${_b})
  target_link_libraries(${_n} PRIVATE navbench navfilter navio navsim navobs navcal navpost navallan navruntime navdrivers benchmark::benchmark_main)
  target_compile_definitions(${_n} PRIVATE NAVD_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()

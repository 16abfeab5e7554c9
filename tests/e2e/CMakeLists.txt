# navd live end to end (label e2e): navtool sim writes a drive, navtool replay
# plays it at its recorded pace onto a pty and Modbus TCP servers on
# 127.0.0.1, navd runs as its own process with the test's NOTIFY_SOCKET and
# UDP outputs on loopback; and the fault tests on the same setup. Each test
# plays its drive in real time: 30 s to 2 minutes.
# LD_PRELOAD libraries for navd: navd_wall_clock_step steps CLOCK_REALTIME
# under it (the wall-clock fault test); navd_timing_probe measures its latency
# and filter ticks at its system calls (scripts/figures, docs/daemon.md).
foreach(_lib wall_clock_step timing_probe)
  add_library(navd_${_lib} MODULE ${_lib}.cpp)
  target_link_libraries(navd_${_lib} PRIVATE ${CMAKE_DL_LIBS})
endforeach()
navd_add_test(test_e2e LABEL e2e TIMEOUT 300
              SOURCES e2e_test.cpp fault_test.cpp live_drive.cpp pty_relay.cpp tcp_proxy.cpp
              LIBS navmon navpost navreplay navdrivers navconfig)
target_compile_definitions(test_e2e PRIVATE NAVD_WALL_CLOCK_STEP_LIB="$<TARGET_FILE:navd_wall_clock_step>")
add_dependencies(test_e2e navd navtool navd_wall_clock_step)

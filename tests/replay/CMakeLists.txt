# navtool replay against real interfaces (ptys, libmodbus over TCP on loopback
# and RTU over a pty), on drives the simulator writes; CAN by its framing and
# its open error (this kernel has no CAN).
navd_add_test(test_replay LABEL unit SOURCES replay_test.cpp LIBS navreplay navtransport)
add_dependencies(test_replay navtool)

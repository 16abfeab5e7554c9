# The transports against real ptys (openpty, socat) and libmodbus servers the
# tests start themselves; CAN and GPIO through their open errors and their
# pure frame/event decoding (this kernel has neither).
navd_add_test(test_transport LABEL unit
  SOURCES backoff_test.cpp serial_port_test.cpp modbus_client_test.cpp can_test.cpp gpio_test.cpp
          register_devices_test.cpp gps_serial_driver_test.cpp
          modbus_server.cpp socat_pair.cpp
  LIBS navtransport util)

# Not a test: prints how long one 120-register read takes over RTU (socat
# pty pair) and TCP, for docs/transports.md.
add_executable(transport_timing transport_timing.cpp modbus_server.cpp socat_pair.cpp)
target_link_libraries(transport_timing PRIVATE navtransport)

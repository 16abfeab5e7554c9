# navd's outputs: the NAV and STATUS datagrams, the NMEA sentences, the UDP
# publisher on loopback, sd_notify to a socket of the test's own; and
# `navtool mon` in code and in a real terminal (tmux).
navd_add_test(test_publish LABEL unit
              SOURCES json_writer_test.cpp nav_report_test.cpp status_report_test.cpp
                      nmea_output_test.cpp udp_publisher_test.cpp notify_test.cpp alloc_test.cpp
              LIBS navdaemon navruntime nlohmann_json::nlohmann_json)
navd_add_test(test_mon LABEL unit SOURCES mon_view_test.cpp mon_cli_test.cpp
              LIBS navmon navdaemon navruntime)
add_dependencies(test_mon navtool)

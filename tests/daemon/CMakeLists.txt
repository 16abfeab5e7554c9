# The daemon's pieces in-process (queues, the filter loop, the record queue,
# the state file, the warm start) and navd as a process (replay, live).
navd_add_test(test_daemon LABEL unit
  SOURCES sample_queue_test.cpp replay_test.cpp live_test.cpp internals_test.cpp live_internals_test.cpp
          solution_writer_test.cpp stall_test.cpp
  LIBS navdaemon nlohmann_json::nlohmann_json)
add_dependencies(test_daemon navd navtool)
# Its own executable: the allocation counter interposes malloc for all of it.
navd_add_test(test_daemon_alloc LABEL unit SOURCES filter_thread_alloc_test.cpp LIBS navdaemon)
add_dependencies(test_daemon_alloc navtool)

# The daemon's pieces in-process (queues, the filter loop) and navd as a
# process (replay).
navd_add_test(test_daemon LABEL unit SOURCES sample_queue_test.cpp replay_test.cpp live_test.cpp LIBS navdaemon)
add_dependencies(test_daemon navd navtool)

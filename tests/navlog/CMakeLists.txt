navd_add_test(test_navlog LABEL unit
  SOURCES navlog_test_util.cpp navlog_format_test.cpp navlog_writer_test.cpp navlog_cli_test.cpp
  LIBS navdrivers)
add_dependencies(test_navlog navtool)

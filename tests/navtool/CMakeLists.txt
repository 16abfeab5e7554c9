navd_add_test(test_navtool LABEL unit SOURCES navtool_cli_test.cpp LIBS navsim)
add_dependencies(test_navtool navtool)

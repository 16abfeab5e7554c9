navd_add_test(test_allan LABEL unit SOURCES allan_test.cpp allan_cli_test.cpp LIBS navallan navsim)
add_dependencies(test_allan navtool)

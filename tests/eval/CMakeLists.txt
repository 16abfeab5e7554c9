navd_add_test(test_eval LABEL unit SOURCES eval_test.cpp cmd_eval_test.cpp LIBS navpost)
# cmd_eval_test runs the navtool executable.
add_dependencies(test_eval navtool)

navd_add_test(test_config LABEL unit SOURCES config_loader_test.cpp config_errors_test.cpp
              LIBS navconfig)
# Runs navtool config --check for each of the filter's rules.
navd_add_test(test_config_validation LABEL unit SOURCES config_validation_test.cpp LIBS navconfig navfilter)
add_dependencies(test_config_validation navtool)

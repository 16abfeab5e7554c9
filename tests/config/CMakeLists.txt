navd_add_test(test_config LABEL unit SOURCES config_loader_test.cpp config_errors_test.cpp
              LIBS navconfig)

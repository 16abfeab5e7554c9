navd_add_test(test_runtime_inputs LABEL unit SOURCES time_offset_test.cpp LIBS navruntime)

navd_add_test(test_runtime_inputs LABEL unit SOURCES calibration_prior_test.cpp time_offset_test.cpp LIBS navruntime)

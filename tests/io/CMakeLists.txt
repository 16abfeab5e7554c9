navd_add_test(test_io LABEL unit
  SOURCES roundtrip_test.cpp bad_input_test.cpp kf_gins_test.cpp number_format_test.cpp rtklib_test.cpp
  LIBS navio)

# decoder_test counts allocations (tests/support) to check that decoding
# allocates nothing per sample.
navd_add_test(test_imu LABEL unit
  SOURCES calibration_test.cpp calibration_file_test.cpp calibration_uncertainty_test.cpp decoder_test.cpp
          round_trip_test.cpp
          imu_fixtures.cpp
  LIBS navdrivers)

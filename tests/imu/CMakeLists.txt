# alloc_counter.cpp (tests/filter) interposes malloc to check that decoding
# allocates nothing per sample.
navd_add_test(test_imu LABEL unit
  SOURCES calibration_test.cpp calibration_file_test.cpp decoder_test.cpp round_trip_test.cpp
          imu_fixtures.cpp ${CMAKE_SOURCE_DIR}/tests/filter/alloc_counter.cpp
  LIBS navdrivers)
target_include_directories(test_imu PRIVATE ${CMAKE_SOURCE_DIR}/tests/filter)

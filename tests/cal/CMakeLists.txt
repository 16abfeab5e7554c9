navd_add_test(test_cal LABEL unit
  SOURCES cal_fixtures.cpp tilt_table_test.cpp turn_table_test.cpp mag_cal_test.cpp thermal_test.cpp
          bad_input_test.cpp calibration_file_cal_test.cpp
  LIBS navcal navsim)
add_dependencies(test_cal navtool)
# The paper's end to end check: a 600 s drive run twice through navtool.
navd_add_test(test_cal_end_to_end LABEL accuracy SOURCES cal_fixtures.cpp end_to_end_test.cpp LIBS navcal navsim navpost)
add_dependencies(test_cal_end_to_end navtool)

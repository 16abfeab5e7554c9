navd_add_test(test_accuracy LABEL accuracy TIMEOUT 1200
  SOURCES drive.cpp van_accuracy_test.cpp determinism_test.cpp consistency_test.cpp thermal_test.cpp
          magnetometer_test.cpp raw_path_test.cpp outage_test.cpp static_test.cpp robustness_test.cpp
          rough_car_test.cpp
  LIBS navsim navpost navruntime)

navd_add_test(test_accuracy LABEL accuracy TIMEOUT 1200
  SOURCES drive.cpp van_accuracy_test.cpp determinism_test.cpp consistency_test.cpp thermal_test.cpp
          magnetometer_test.cpp raw_path_test.cpp outage_test.cpp static_test.cpp robustness_test.cpp
          rough_car_test.cpp fault_injection_test.cpp long_drive.cpp long_outage_test.cpp soak.cpp soak_test.cpp
  LIBS navsim navpost navruntime)

# scripts/soak: the day-long drive of issue 14 (not a test: minutes, and memory for a day of samples).
add_executable(soak_drive soak_main.cpp soak.cpp long_drive.cpp drive.cpp)
target_link_libraries(soak_drive PRIVATE navsim navpost navruntime)
target_compile_definitions(soak_drive PRIVATE NAVD_MAGNETIC_DIR_INSTALL="${NAVD_MAGNETIC_DIR_INSTALL}")

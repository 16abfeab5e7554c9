navd_add_test(test_filter LABEL unit
  SOURCES rotation_test.cpp earth_test.cpp strapdown_test.cpp jacobian_test.cpp iekf_test.cpp
          navigator_test.cpp horizon_test.cpp gps_consistency_test.cpp
  LIBS navfilter navsim)

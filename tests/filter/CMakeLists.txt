# alloc_counter.cpp interposes malloc for the whole executable (it only
# counts while a test asks it to).
navd_add_test(test_filter LABEL unit
  SOURCES rotation_test.cpp earth_test.cpp strapdown_test.cpp jacobian_test.cpp iekf_test.cpp
          navigator_test.cpp horizon_test.cpp alloc_counter.cpp
  LIBS navfilter navsim)

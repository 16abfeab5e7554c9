# The filter's own pieces on small fixtures (filter_fixtures.h): the filter
# library alone, as a filter-only consumer links it.
navd_add_test(test_filter LABEL unit
  SOURCES rotation_test.cpp earth_test.cpp strapdown_test.cpp jacobian_test.cpp iekf_test.cpp
          gps_consistency_test.cpp
  LIBS navfilter)
# The Navigator and its delayed horizon need a drive with truth (van_replay.h):
# the simulator's van drive.
navd_add_test(test_navigator LABEL unit
  SOURCES navigator_test.cpp horizon_test.cpp
  LIBS navfilter navsim)

# The observability Gramian (filter/observability.h) of the filter's own
# linearization on short simulated runs (docs/observability/ scenarios),
# against the analytic answers of the paper's section 4.
navd_add_test(test_obs LABEL unit
  SOURCES gramian_test.cpp observability_test.cpp
  LIBS navobs navsim)

navd_add_test(test_sim LABEL unit
  SOURCES trajectory_test.cpp scenario_test.cpp sensor_test.cpp simulation_test.cpp rough_test.cpp
  LIBS navsim)

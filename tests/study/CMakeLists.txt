# The calibration study (tools/study/, navtool study) on a shortened static
# test and drive: the ordering the paper found (docs/study.md).
navd_add_test(test_study LABEL unit
  SOURCES study_test.cpp
  LIBS navstudy)

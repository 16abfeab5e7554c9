# The real recordings of ../shared/data/real (docs/real_data.md), end to end.
# Not in the source tree (their licence travels with them): the tests exist
# only where the data does.
set(NAVD_REAL_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data/real" CACHE PATH "folder of the real recordings")
if(EXISTS "${NAVD_REAL_DATA_DIR}/walk_0827/imu_1730.csv")
  navd_add_test(test_real LABEL accuracy SOURCES walk_test.cpp LIBS navruntime)
  target_compile_definitions(test_real PRIVATE NAVD_REAL_DATA_DIR="${NAVD_REAL_DATA_DIR}")
else()
  message(STATUS "no real recordings in ${NAVD_REAL_DATA_DIR}: test_real not built")
endif()

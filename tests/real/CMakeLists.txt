# The real recordings of ../shared/data/real (docs/real_data.md), end to end.
# Not in the source tree (their licence travels with them): the tests exist
# only where the data does.
set(NAVD_REAL_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data/real" CACHE PATH "folder of the real recordings")
if(EXISTS "${NAVD_REAL_DATA_DIR}/walk_0827/imu_1730.csv")
  navd_add_test(test_real LABEL accuracy SOURCES walk_test.cpp LIBS navruntime)
  target_compile_definitions(test_real PRIVATE NAVD_REAL_DATA_DIR="${NAVD_REAL_DATA_DIR}")
else()
  # A warning, not a status line: scripts/build hides cmake's output, and a
  # clone outside the workspace once ran every test but these and passed.
  message(WARNING "no real recordings in ${NAVD_REAL_DATA_DIR}: test_real (RealWalk.*) is not built and "
                  "does not run; set -DNAVD_REAL_DATA_DIR=<folder with walk_0827/> to run it")
endif()

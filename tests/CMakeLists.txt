include(GoogleTest)

# navd_add_test(NAME LABEL unit|accuracy SOURCES ... LIBS ...)
# One executable per area; every GoogleTest case becomes a ctest test carrying
# LABEL, so `ctest -L unit` runs the fast tests and `ctest -L accuracy` the
# simulated-drive accuracy runs.
function(navd_add_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} navtestsupport GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    NAVD_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
    NAVD_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    NAVD_BINARY_DIR="${CMAKE_BINARY_DIR}"
    NAVD_MAGNETIC_DIR_INSTALL="${NAVD_MAGNETIC_DIR_INSTALL}")
  # NO_PRETTY_VALUES: parameterised tests are named by their generators, not
  # by the bytes of their parameter.
  gtest_discover_tests(${name} NO_PRETTY_VALUES
    PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT} ENVIRONMENT "NAVD_DATA_DIR=${NAVD_DATA_DIR_BUILD}"
    DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB _areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_d ${_areas})
  if(IS_DIRECTORY ${_d} AND EXISTS ${_d}/CMakeLists.txt)
    add_subdirectory(${_d})
  endif()
endforeach()

# Fuzz targets, one per reader of outside bytes (docs/reliability.md). Each
# <target>_fuzz.cpp defines LLVMFuzzerTestOneInput and checks an invariant.
# NAVD_FUZZ (clang): fuzz_<target> linked with libFuzzer, for scripts/fuzz.
# Otherwise (the gcc test build): fuzz_<target> is the same harness behind
# replay_main.cpp, and ctest fuzz_inputs.<target> runs every committed seed
# (corpus/<target>) and regression input (regressions/<target>) through it.
add_library(navfuzzsupport STATIC fuzz_support.cpp fuzz_records.cpp)
target_include_directories(navfuzzsupport PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(navfuzzsupport PUBLIC navdrivers)

function(navd_fuzz_target name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp ${ARGN})
  target_link_libraries(fuzz_${name} PRIVATE navfuzzsupport navio navconfig navdrivers)
  if(NAVD_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${name} PRIVATE replay_main.cpp)
    set(_dirs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
      list(APPEND _dirs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    endif()
    add_test(NAME fuzz_inputs.${name} COMMAND fuzz_${name} ${_dirs})
    set_tests_properties(fuzz_inputs.${name} PROPERTIES LABELS unit TIMEOUT 60)
  endif()
endfunction()

navd_fuzz_target(gps_lexer)
navd_fuzz_target(gps_decoder)
navd_fuzz_target(adc_imu ${PROJECT_SOURCE_DIR}/tests/imu/imu_fixtures.cpp)
navd_fuzz_target(mag)
navd_fuzz_target(navlog_reader)
navd_fuzz_target(navlog_roundtrip)
navd_fuzz_target(config)
navd_fuzz_target(calibration)
navd_fuzz_target(csv)
navd_fuzz_target(importers)

# The seed writer, run by hand when a format changes (docs/reliability.md).
if(NOT NAVD_FUZZ)
  add_executable(fuzz_make_seeds make_seeds.cpp ${PROJECT_SOURCE_DIR}/tests/imu/imu_fixtures.cpp)
  target_link_libraries(fuzz_make_seeds PRIVATE navfuzzsupport navio navdrivers)
endif()

# decoder_test counts allocations (tests/support) to check that decoding
# allocates nothing; capture_test runs the navtool binary.
navd_add_test(test_gps LABEL unit
  SOURCES lexer_test.cpp documented_test.cpp parser_test.cpp assembler_test.cpp receiver_test.cpp
          roundtrip_test.cpp clock_test.cpp decoder_test.cpp setup_test.cpp capture_test.cpp
          time_crossing_test.cpp
  LIBS navdrivers)
add_dependencies(test_gps navtool)

# The regression corpus: one ctest per capture, its output against <capture>.chk.
file(GLOB _gps_corpus CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/tests/data/gps/corpus/*.nmea ${CMAKE_SOURCE_DIR}/tests/data/gps/corpus/*.ubx
     ${CMAKE_SOURCE_DIR}/tests/data/gps/corpus/*.bin ${CMAKE_SOURCE_DIR}/tests/data/gps/corpus/*.navlog)
foreach(_c ${_gps_corpus})
  get_filename_component(_n ${_c} NAME)
  add_test(NAME gps_corpus.${_n}
           COMMAND ${CMAKE_COMMAND} -DNAVTOOL=$<TARGET_FILE:navtool>
                   -DDIR=${CMAKE_SOURCE_DIR}/tests/data/gps/corpus -DCAPTURE=${_n}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/corpus_check.cmake)
  set_tests_properties(gps_corpus.${_n} PROPERTIES LABELS unit)
endforeach()

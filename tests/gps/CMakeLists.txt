# decoder_test counts allocations (tests/support) to check that decoding
# allocates nothing; capture_test runs the navtool binary.
navd_add_test(test_gps LABEL unit
  SOURCES lexer_test.cpp documented_test.cpp parser_test.cpp assembler_test.cpp
          roundtrip_test.cpp clock_test.cpp decoder_test.cpp setup_test.cpp capture_test.cpp
  LIBS navdrivers)
add_dependencies(test_gps navtool)

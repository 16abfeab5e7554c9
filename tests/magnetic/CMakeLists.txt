navd_add_test(test_magnetic LABEL unit SOURCES magnetic_field_test.cpp LIBS navruntime)

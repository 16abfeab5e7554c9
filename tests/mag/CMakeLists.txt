navd_add_test(test_mag LABEL unit
  SOURCES mag_serial_test.cpp mag_modbus_test.cpp mag_can_test.cpp mag_config_test.cpp
          mag_roundtrip_test.cpp
  LIBS navdrivers)

// Example messages from the protocols' own documentation, byte-exact: each
// is kept only because its documented checksum verifies (tested in
// documented_test.cpp), which proves the bytes were copied exactly.
#pragma once

#include "tests/gps/gps_test_util.h"

namespace navd::test::doc {

// NMEA: the GGA/RMC/VTG/GSA examples of the NMEA reference pages (Dale
// DePriest, "NMEA data", reproduced in gpsd's "NMEA Revealed").
inline const char* kGga = "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47";
inline const char* kRmc =
    "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A";
inline const char* kVtg = "$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48";
inline const char* kGsa = "$GPGSA,A,3,04,05,,09,12,,,24,,,,,2.5,1.3,2.1*39";
// "NMEA Revealed" (E. S. Raymond), ZDA.
inline const char* kZda = "$GPZDA,201530.00,04,07,2002,00,00*60";
// Trimble, "NMEA-0183 messages" reference (GST and GGA pages).
inline const char* kTrimbleGst = "$GPGST,172814.0,0.006,0.023,0.020,273.6,0.023,0.020,0.031*6A";
inline const char* kTrimbleGga =
    "$GPGGA,172814.0,3723.46587704,N,12202.26957864,W,2,6,1.2,18.893,M,-25.669,M,2.0,0031*4F";
// NovAtel OEM7 Commands and Logs Reference, NMEA logs (GPRMC with the seven
// decimals of minutes that survey receivers print; GPGGA RTK; GPVTG).
inline const char* kNovatelRmc =
    "$GPRMC,144326.00,A,5107.0017737,N,11402.3291611,W,0.080,323.3,210307,0.0,E,A*20";
inline const char* kNovatelGga =
    "$GPGGA,202530.00,5109.0262,N,11401.8407,W,5,40,0.5,1097.36,M,-17.00,M,18,TSTR*61";
inline const char* kNovatelVtg = "$GPVTG,172.516,T,155.295,M,0.049,N,0.090,K,D*2B";

// UBX: the MON-VER poll (class 0x0A id 0x04, empty payload), and CFG-RATE
// at 100 ms / 1 cycle / GPS time as printed in u-blox's application notes.
inline Bytes ubx_mon_ver_poll() { return {0xB5, 0x62, 0x0A, 0x04, 0x00, 0x00, 0x0E, 0x34}; }
inline Bytes ubx_cfg_rate_10hz() {
  return {0xB5, 0x62, 0x06, 0x08, 0x06, 0x00, 0x64, 0x00, 0x01, 0x00, 0x01, 0x00, 0x7A, 0x12};
}

// NovAtel OEM7 Commands and Logs Reference, "32-Bit CRC": the BESTPOSB log
// given as a C array, CRC 42 DC 4C 48 at its end (week 1427, FINESTEERING,
// SOL_COMPUTED SINGLE).
inline Bytes novatel_bestposb() {
  return {0xAA, 0x44, 0x12, 0x1C, 0x2A, 0x00, 0x02, 0x20, 0x48, 0x00, 0x00, 0x00, 0x90, 0xB4,
          0x93, 0x05, 0xB0, 0xAB, 0xB9, 0x12, 0x00, 0x00, 0x00, 0x00, 0x45, 0x61, 0xBC, 0x0A,
          0x00, 0x00, 0x00, 0x00, 0x10, 0x00, 0x00, 0x00, 0x1B, 0x04, 0x50, 0xB3, 0xF2, 0x8E,
          0x49, 0x40, 0x16, 0xFA, 0x6B, 0xBE, 0x7C, 0x82, 0x5C, 0xC0, 0x00, 0x60, 0x76, 0x9F,
          0x44, 0x9F, 0x90, 0x40, 0xA6, 0x2A, 0x82, 0xC1, 0x3D, 0x00, 0x00, 0x00, 0x12, 0x5A,
          0xCB, 0x3F, 0xCD, 0x9E, 0x98, 0x3F, 0xDB, 0x66, 0x40, 0x40, 0x00, 0x30, 0x30, 0x30,
          0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x0B, 0x0B, 0x00, 0x00, 0x00, 0x06,
          0x00, 0x03, 0x42, 0xDC, 0x4C, 0x48};
}

}  // namespace navd::test::doc

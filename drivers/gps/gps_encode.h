// Encoders for the simulator: a GpsEpoch to the bytes a receiver would send
// (the inverses of the parsers). Each appends to `out`. Resolutions, which
// bound the round trip encode -> decode (docs/gps.md):
//   NMEA   time 0.01 s; lat/lon 1e-7 arc-minute (0.19 mm); altitude and
//          separation 1 mm; speed 0.001 knot; course 0.001 deg; GST sigmas 1 mm
//   UBX    NAV-PVT: time 1 ms; lat/lon 1e-7 deg (11 mm); heights, hAcc, vAcc 1 mm;
//          velocity, sAcc 1 mm/s
//   NovAtel BESTXYZB: time 1 ms; position and velocity as doubles; sigmas as floats
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/gps/gps_epoch.h"

namespace navd::drv::gps {

/// Which sentences encode_nmea writes, in this order: GGA RMC VTG GST ZDA.
struct NmeaSentences {
  bool gga = true, rmc = true, vtg = true, gst = true, zda = true;
  std::string talker = "GP";  // two letters
};

/// One "$...*hh\r\n" sentence from its body (the characters between '$' and '*').
void append_nmea(const char* body, std::vector<std::uint8_t>& out);
/// One UBX packet: sync, class, id, length, payload, Fletcher checksum.
void append_ubx(std::uint8_t cls, std::uint8_t id, const std::uint8_t* payload, std::size_t n,
                std::vector<std::uint8_t>& out);

/// The epoch's NMEA sentences; GGA altitude = alt_msl_m when known, else the
/// ellipsoidal height with separation 0. Requires e.h_m. VTG/RMC carry the
/// horizontal velocity, GST the sigmas (empty fields where the epoch has none).
void encode_nmea(const GpsEpoch& e, std::vector<std::uint8_t>& out,
                 const NmeaSentences& which = {});
/// UBX NAV-PVT with UTC fields from leap_s (valid, fully resolved).
void encode_ubx_nav_pvt(const GpsEpoch& e, std::vector<std::uint8_t>& out);
/// NovAtel BESTXYZB (FINESTEERING); NED sigmas rotated to ECEF, keeping the
/// diagonal (exact for isotropic sigmas).
void encode_bestxyzb(const GpsEpoch& e, std::vector<std::uint8_t>& out);
/// One of the three by protocol; Auto throws std::invalid_argument.
void encode_epoch(GpsProtocol p, const GpsEpoch& e, std::vector<std::uint8_t>& out);

}  // namespace navd::drv::gps

// Shared helpers of the GPS tests: byte strings, packet collection, epoch
// collection and a reference epoch for round trips.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/gps/gps_assembler.h"
#include "drivers/gps/gps_epoch_decoder.h"
#include "drivers/gps/gps_lexer.h"
#include "drivers/gps/gps_time.h"

namespace navd::test {

using Bytes = std::vector<std::uint8_t>;

inline Bytes bytes(const std::string& s) { return Bytes(s.begin(), s.end()); }
inline Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}
inline Bytes nmea_line(const std::string& s) { return bytes(s + "\r\n"); }

inline double deg(double d) { return d * M_PI / 180.0; }

/// Epoch collector.
struct Epochs : drv::gps::EpochSink {
  std::vector<drv::gps::GpsEpoch> v;
  void epoch(const drv::gps::GpsEpoch& e) override { v.push_back(e); }
};

/// Decodes a whole capture as `navtool decode` does.
inline std::vector<drv::gps::GpsEpoch> decode_all(
    const Bytes& b, drv::gps::GpsProtocol p = drv::gps::GpsProtocol::Auto, int leap_s = 18) {
  drv::gps::GpsEpochDecoder d(p, leap_s);
  Epochs out;
  d.feed(b.data(), b.size(), 0, out);
  d.finish(0, out);
  return out.v;
}

/// A survey-grade epoch with every field set, at 2026-12-13 10:20:30.40 UTC.
inline drv::gps::GpsEpoch reference_epoch() {
  drv::gps::GpsEpoch e;
  e.leap_s = 18;
  e.gps_ns = drv::gps::utc_to_gps_ns(drv::gps::days_from_civil(2026, 12, 13),
                                     ((10 * 60 + 20) * 60 + 30) * 1000 + 400, 18);
  e.lat_rad = deg(48.1173123456);
  e.lon_rad = deg(-11.5166654321);
  e.h_m = 592.3456;
  e.alt_msl_m = 545.4321;
  e.v_ne_mps = Eigen::Vector2d(3.456, -7.891);
  e.v_d_mps = 0.123;
  e.fix = GpsFix::RtkFixed;
  e.num_sv = 14;
  e.hdop = 0.8;
  e.pdop = 1.4;
  e.sigma_r_n_m = Eigen::Vector3d(0.021, 0.021, 0.034);
  e.sigma_v_mps = 0.03;
  return e;
}

}  // namespace navd::test

// One navigation epoch of a GPS receiver, protocol-independent: what the
// epoch assembler (gps_assembler.h) builds from a cycle's sentences or
// packets and what the encoders (gps_encode.h) write. Unknown fields are
// empty optionals; nothing here is defaulted silently.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <optional>

#include "core/samples.h"

namespace navd::drv::gps {

enum class GpsProtocol : std::uint8_t { Auto = 0, Nmea = 1, Ubx = 2, Novatel = 3 };

/// "auto", "nmea", "ubx", "novatel".
const char* protocol_name(GpsProtocol p);
/// Inverse of protocol_name; throws std::invalid_argument naming the accepted values.
GpsProtocol parse_protocol(const char* name);

/// Fix classes in increasing order of trust, what min_fix compares (GpsFix's
/// numbers are gps.csv's, which put RTK fixed before float): none < time_only
/// < manual < unverified < dead_reckoning < simulator < single < differential
/// < rtk_float < rtk_fixed.
int fix_rank(GpsFix f);
/// The names above, as in the config's min_fix and navtool decode's "fix".
const char* fix_name(GpsFix f);

struct GpsEpoch {
  GpsProtocol protocol = GpsProtocol::Nmea;
  std::int64_t gps_ns = 0;  // time of validity: ns since the GPS epoch, GPS time scale
  int leap_s = 18;          // GPS - UTC in force (from the receiver or the config)
  std::int64_t t_rx_ns = 0;  // arrival (monotonic) of the last packet of the epoch

  double lat_rad = 0.0, lon_rad = 0.0;
  std::optional<double> h_m;          // above the WGS84 ellipsoid; never an MSL altitude
  std::optional<double> alt_msl_m;    // above mean sea level (the receiver's geoid)
  std::optional<Eigen::Vector2d> v_ne_mps;  // horizontal velocity, north and east
  std::optional<double> speed_mps;  // horizontal: |v_ne_mps|, or alone without a course
  std::optional<double> v_d_mps;            // down; NMEA has none
  GpsFix fix = GpsFix::None;
  std::optional<int> num_sv;  // satellites used
  std::optional<double> hdop, vdop, pdop;
  std::optional<Eigen::Vector3d> sigma_r_n_m;  // one-sigma N, E, D (m)
  std::optional<double> sigma_v_mps;           // one-sigma per velocity axis (m/s)

  /// The NED velocity with 0 where a component is unknown.
  Eigen::Vector3d v_n_mps() const;
  /// Sets v_ne_mps and speed_mps (and v_d_mps from a NED velocity).
  void set_velocity_ne(const Eigen::Vector2d& v_ne);
  void set_velocity_n(const Eigen::Vector3d& v_n);
};

}  // namespace navd::drv::gps

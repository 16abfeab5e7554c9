#include "tools/cal/tables.h"

#include <stdexcept>

#include "core/units.h"
#include "filter/earth.h"
#include "filter/rotation.h"
#include "geodesy/wgs84.h"
#include "io/read_report.h"

namespace navd::cal {

Eigen::Vector3d specific_force_at_rest(const Geodetic& site, double roll_rad, double pitch_rad) {
  const Eigen::Vector3d g_n =
      earth::C_n_e(site.lat_rad, site.lon_rad).transpose() * earth::gravity_e(earth::geodetic_to_ecef(site));
  return euler_to_C_b_n(roll_rad, pitch_rad, 0.0).transpose() * -g_n;
}

Eigen::Vector3d table_rate(char axis, double rate_radps, double lat_rad) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  w(axis - 'x') = rate_radps + earth::kOmega_ie_radps * std::sin(lat_rad);
  return w;
}

InertialResult calibrate_tilt_table(const std::string& path, const Geodetic& site) {
  const CalCsv in(path, {"roll_deg", "pitch_deg", "v_ax_V", "v_ay_V", "v_az_V"});
  std::vector<Position> pos = group_positions(in, {"roll_deg", "pitch_deg"}, {"v_ax_V", "v_ay_V", "v_az_V"});
  const std::size_t roll = in.column("roll_deg"), pitch = in.column("pitch_deg");
  for (Position& p : pos)
    p.truth = specific_force_at_rest(site, in.number(p.first_row, roll) * kDegToRad,
                                     in.number(p.first_row, pitch) * kDegToRad);
  return fit_inertial(std::move(pos), Sensor::Accel);
}

InertialResult calibrate_turn_table(const std::string& path, double lat_rad) {
  const CalCsv in(path, {"axis", "rate_dps", "v_gx_V", "v_gy_V", "v_gz_V"});
  const std::size_t axis = in.column("axis"), rate = in.column("rate_dps");
  for (std::size_t r = 0; r < in.rows(); ++r) {
    const std::string& a = in.text(r, axis);
    if (a != "x" && a != "y" && a != "z")
      throw io::FormatError(path, in.line(r), "axis", "'" + a + "': expected x, y or z");
  }
  std::vector<Position> pos = group_positions(in, {"axis", "rate_dps"}, {"v_gx_V", "v_gy_V", "v_gz_V"});
  for (Position& p : pos)
    p.truth = table_rate(in.text(p.first_row, axis)[0], in.number(p.first_row, rate) * kDegToRad, lat_rad);
  return fit_inertial(std::move(pos), Sensor::Gyro);
}

}  // namespace navd::cal

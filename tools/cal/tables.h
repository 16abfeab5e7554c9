// The tilt-table and turn-table procedures (Lorga et al., sec. 3.1; formats
// in docs/calibration.md): the true input of every position, then
// fit_inertial.
//
// Tilt table: at rest at roll phi and pitch theta (the table's heading taken
// as north), the specific force is f_b = C_b_n^T (-g_n), g_n the WGS84 normal
// gravity (gravitation plus centrifugal, GeographicLib::NormalGravity through
// earth::gravity_e) at the site.
// Turn table: the named axis points up and the table turns at rate w about
// up; that axis senses w + Omega_ie sin(lat). The horizontal Earth rate
// (Omega_ie cos(lat), <= 15 deg/h) turns with the table and averages out over
// whole turns; at rest it is not modelled (it stays in the residuals).
#pragma once

#include <Eigen/Dense>
#include <string>

#include "core/geodetic.h"
#include "tools/cal/inertial_fit.h"

namespace navd::cal {

/// f_b (m/s^2) of a body at rest at the site with that roll and pitch (rad).
Eigen::Vector3d specific_force_at_rest(const Geodetic& site, double roll_rad, double pitch_rad);

/// The rates (rad/s) the gyros of a body with `axis` ('x', 'y', 'z') up sense
/// on a table turning at rate_radps about up, at latitude lat_rad.
Eigen::Vector3d table_rate(char axis, double rate_radps, double lat_rad);

/// tilt.csv to the accelerometer fits. Throws io::FormatError or
/// std::invalid_argument with what is wrong.
InertialResult calibrate_tilt_table(const std::string& tilt_csv, const Geodetic& site);

/// turn.csv to the gyro fits.
InertialResult calibrate_turn_table(const std::string& turn_csv, double lat_rad);

}  // namespace navd::cal

// `navtool cal apply`: a calibration applied to the raw columns of any
// calibration input (docs/calibration.md), for checking it on held-back data.
// v_ax_V.. become accel_{x,y,z}_mps2 and v_gx_V.. gyro_{x,y,z}_radps (the
// polynomials, then the thermal bias at temp_C when the file has both),
// mag_{x,y,z}_nT are replaced by their calibrated values; every other column
// is copied as written, in its place.
#pragma once

#include <string>
#include <vector>

#include "drivers/imu/calibration.h"
#include "tools/cal/mag_cal_file.h"

namespace navd::cal {

struct Calibrations {
  bool has_imu = false, has_mag = false;
  drv::ImuCalibration imu;
  MagCalibration mag;
  bool manufacturer = false;  // use the scale-and-bias model instead of equations 2 and 3
};

/// Reads each file, an IMU calibration (drivers/imu/calibration_file.h) or a
/// magnetometer one (mag_cal_file.h), told apart by their content.
Calibrations load_calibrations(const std::vector<std::string>& paths);

/// The polynomials of the chosen model, when the calibration has them.
bool accel_polynomial(const Calibrations& c, drv::TriadPolynomial& p);
bool gyro_polynomial(const Calibrations& c, drv::TriadPolynomial& p);

/// Writes out_csv; returns what was converted ("accelerometers, gyros: 1000 rows").
/// Throws when the input has none of the raw columns the calibrations cover.
std::string apply_calibrations(const Calibrations& c, const std::string& in_csv, const std::string& out_csv);

}  // namespace navd::cal

// The filter's initial sensor-error uncertainty from the IMU calibration in
// use (docs/calibration.md, "What the filter takes from it"): biases and
// scale factors from the calibration's errors at rest, level in the vehicle
// (drivers/imu/calibration_uncertainty.h), and the cross-axis terms in the
// filter's frame convention, where the body frame is the accelerometer triad
// (docs/filter.md, section 2). The accelerometers' cross-axis error E_a then
// splits into the non-orthogonality n_ij = E_ij + E_ji (i > j) and a small
// rotation R_ij = E_ij (i < j, R skew) of the triad that is attitude; the
// gyros' misalignment relative to that body frame is E_g - R, so it carries
// the rotation's variance too.
#pragma once

#include <string>

#include "config/config_loader.h"
#include "drivers/imu/calibration_uncertainty.h"
#include "filter/filter_config.h"

namespace navd::runtime {

/// The calibration's uncertainty in the config's model, the accelerometers at
/// rest with the vehicle level: f = C_b_v^T (0, 0, -g0) in body axes.
drv::CalibrationUncertainty uncertainty_at_rest(const NavdConfig& cfg, const drv::ImuCalibration& cal);

/// Variances of the filter's sensor-error states from the calibration's.
CalibrationPrior calibration_prior(const drv::CalibrationUncertainty& u);

/// One line for the user, in the config's units: "calibration's 1-sigma at
/// rest: accel bias x y z mg ..."; empty when the calibration carries no
/// uncertainty.
std::string describe(const drv::CalibrationUncertainty& u);

}  // namespace navd::runtime

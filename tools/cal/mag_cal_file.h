// The magnetometer calibration file `navtool cal mag` writes (docs/
// calibration.md): a [mag] table with exactly the navd.toml keys
// hard_iron_nT and soft_iron (B_meas = soft_iron B_true + hard_iron), so the
// table can be pasted into a config as it is, and a [mag_fit] record of the
// fit (reference field, correction matrix, covariance, held terms, residuals)
// that navd does not read. `navtool run --mag-cal FILE` and `navtool cal
// merge` take the [mag] keys from it.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "tools/cal/mag_fit.h"

namespace navd::cal {

struct MagCalibration {
  Eigen::Vector3d hard_iron_nT = Eigen::Vector3d::Zero();
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();
  Eigen::Vector3d apply(const Eigen::Vector3d& m_nT) const {
    return soft_iron.partialPivLu().solve(m_nT - hard_iron_nT);
  }
};

/// Writes the file; throws std::runtime_error naming the path when it
/// cannot, std::invalid_argument for a non-finite value (nothing written).
void write_mag_calibration(const MagFit& fit, const std::string& path);

/// Whether the TOML file at path is a magnetometer calibration (has [mag]).
bool is_mag_calibration(const std::string& path);

/// Reads the [mag] keys, strictly: errors "FILE:LINE: key 'mag.soft_iron':
/// why" (std::runtime_error) for a missing or unknown key, a wrong shape, a
/// non-finite or singular soft_iron.
MagCalibration read_mag_calibration(const std::string& path);

}  // namespace navd::cal

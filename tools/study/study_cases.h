// The four calibration configurations of the paper's study (Lorga et al.,
// sections 4.2 and 4.3, Figs. 6 to 9): without off-line calibration, with it,
// with the filter's bias states alone, and with both (docs/study.md).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>

#include "config/config_loader.h"

namespace navd::study {

struct StudyCase {
  const char* name;  // none, offline, online, both
  const char* title;
  bool offline;  // equations 2 and 3 with charge injection, and the magnetometer calibration
  bool online;   // accelerometer and gyro bias states in the filter
};

/// The four cases in the paper's order of improvement.
const std::array<StudyCase, 4>& study_cases();

/// The magnetometer's off-line calibration (navd.toml's [mag] keys).
struct MagCorrection {
  Eigen::Vector3d hard_iron_nT = Eigen::Vector3d::Zero();
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();
};

/// `navtool cal mag` (tools/cal/mag_fit.h) on the simulated cal-mag rotation
/// (tools/sim/cal_sim.h, the van's magnetometer and site) written into dir;
/// the reference magnitude is the config's magnetic model at the site and
/// date. Writes dir/mag_cal.toml. summary gets the fit's norm residuals.
MagCorrection offline_mag_calibration(const NavdConfig& cfg, std::uint64_t seed, const std::string& dir,
                                      std::string& summary);

/// The recording's config turned into one case:
/// - off-line: the card's paper model (equations 2, 3, charge injection) and
///   the magnetometer calibration `mag`; without: the manufacturer's scale and
///   bias, the magnetometer uncalibrated (identity) with its magnitude and
///   dip gates opened (an uncalibrated fluxgate is off the reference by
///   thousands of nT: gated, it would never be fused and the comparison
///   would be of GPS heading alone);
/// - on-line: the accelerometer and gyro bias states on; without: off.
/// The solution comes at output_rate_hz (the study's plots and windows).
NavdConfig case_config(const NavdConfig& recorded, const StudyCase& c, const MagCorrection& mag,
                       double output_rate_hz);

}  // namespace navd::study

// The four calibration configurations of the paper's study (Lorga et al.,
// sections 4.2 and 4.3, Figs. 6 to 9): without off-line calibration, with it,
// with the filter's bias states alone, and with both (docs/study.md).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>

#include "config/config_loader.h"
#include "drivers/imu/calibration.h"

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

/// The IMU's off-line calibration by `navtool cal accel` and `navtool cal
/// gyro` (tools/cal/tables.h): the cal-tilt and cal-turn tables simulated for
/// the recorded ADC card (tools/sim/cal_sim.h) into dir, fitted, and stored
/// over the card's file as `--base` does (its charge-injection kappa,
/// temperature channels and thermal model kept: a tilt or turn table
/// measures none of them). Writes dir/calibration.toml, whose path it
/// returns, and the fits' reports dir/accel_fit.txt, dir/gyro_fit.txt;
/// summary gets the fits' residuals.
std::string offline_imu_calibration(const drv::ImuCalibration& card, std::uint64_t seed, const std::string& dir,
                                    std::string& summary);

/// The recording's config turned into one case:
/// - off-line: the paper model (equations 2, 3, charge injection) of
///   imu_file (empty: the recorded card's own, the simulator's true
///   coefficients) and the magnetometer calibration `mag`; without: the
///   recorded card's manufacturer scale and
///   bias, the magnetometer uncalibrated (identity) with its magnitude and
///   dip gates opened (an uncalibrated fluxgate is off the reference by
///   thousands of nT: gated, it would never be fused and the comparison
///   would be of GPS heading alone);
/// - on-line: the accelerometer and gyro bias states on; without: off.
/// The solution comes at output_rate_hz (the study's plots and windows).
NavdConfig case_config(const NavdConfig& recorded, const StudyCase& c, const std::string& imu_file,
                       const MagCorrection& mag, double output_rate_hz);

}  // namespace navd::study

// A short simulated van drive (`navtool sim --scenario van --seed 1`),
// written once per test process into a temporary directory and shared by the
// tests that need a realistic recording (navd.toml, imu/gps/mag.csv,
// raw.navlog, truth.csv).
#pragma once

#include <string>

namespace navd::test {

/// The directory of the drive, simulated for `duration_s` on first use.
/// Throws std::runtime_error when navtool fails.
const std::string& van_drive_dir(double duration_s = 120.0);

}  // namespace navd::test

// The calibration scenarios of navtool sim, written once per test program
// into a private directory, and helpers to read the CSVs navtool writes.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "tests/support/process.h"
#include "tools/cal/cal_csv.h"

namespace navd::test {

/// The directory of scenario `name` (seed 1), simulated on first use.
const std::string& scenario_dir(const std::string& name);

/// A fresh directory for one test's outputs.
std::string out_dir(const std::string& test);

/// Rows of three columns of a CSV as vectors.
std::vector<Eigen::Vector3d> columns3(const cal::CalCsv& in, const std::string& x, const std::string& y,
                                      const std::string& z);

struct HeadingError {
  double rms_deg = 0.0, max_deg = 0.0;
};

/// The levelled compass (filter/fuse_mag.h) on B (magnetometer axes taken as
/// body axes) against the file's roll_deg, pitch_deg, heading_deg, with the
/// WMM2025 field at the calibration site.
HeadingError compass_error(const cal::CalCsv& in, const std::vector<Eigen::Vector3d>& B);

/// RMS over every component of a - b (per axis, as the figures).
double rms_error(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);

}  // namespace navd::test

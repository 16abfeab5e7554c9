// Accuracy of a navigation solution against the truth (navtool eval): errors
// solution minus truth per epoch, their RMS and maximum, normalised errors
// against the solution's sigmas, and the NEES against its covariance.
//
// Errors: position in the local NED frame at the truth point (m), velocity
// NED (m/s), roll, pitch and heading differences (deg, wrapped into
// (-180, 180]). The attitude error for the NEES is the rotation vector psi
// with C_b_n(solution) = Exp(psi) C_b_n(truth), resolved in NED (rad), the
// quantity whose covariance solution.csv's P_6..8 columns hold.
// NEES consistency: Bar-Shalom, Li, Kirubarajan, "Estimation with
// Applications to Tracking and Navigation", sec. 5.4.2.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "io/nav_table.h"

namespace navd::post {

using Vector9d = Eigen::Matrix<double, 9, 1>;

/// Names of the nine error components in the order of the arrays below:
/// north_m, east_m, down_m, vn_mps, ve_mps, vd_mps, roll_deg, pitch_deg, heading_deg.
const std::array<std::string, 9>& error_component_names();

/// The two-sided 95% band of the chi-square distribution with 3 dof.
constexpr double kNees3Low = 0.2158;
constexpr double kNees3High = 9.348;

struct EvalEpoch {
  double t_s = 0.0;
  Vector9d error;          // solution minus truth, units as error_component_names()
  Vector9d sigma;          // the solution's one-sigma in the same units; NaN without sigmas
  Eigen::Vector3d psi_rad;  // attitude error rotation vector, NED
  Eigen::Vector3d nees;    // position, velocity, attitude; NaN without covariance
};

struct ComponentStats {
  double rms = 0.0;
  double max_abs = 0.0;
  double normalised_rms = 0.0;  // RMS of error / sigma; NaN without sigmas
};

struct NeesStats {
  double mean = 0.0;              // ~3 for a consistent filter
  double fraction_in_band = 0.0;  // of epochs with NEES in [kNees3Low, kNees3High]
  std::size_t epochs = 0;         // epochs with a positive definite covariance block
};

struct EvalResult {
  double from_s = 0.0;
  std::size_t outside_truth = 0;  // solution epochs from from_s on outside the truth's time span
  std::array<ComponentStats, 9> stats{};
  bool has_sigma = false;       // all nine sigma columns present
  bool has_covariance = false;  // all 45 P_i_j columns present
  NeesStats nees_position, nees_velocity, nees_attitude;
  std::vector<EvalEpoch> epochs;  // the evaluated epochs (t_s >= from_s, inside the truth)
};

/// Interpolates the truth to the solution epochs (linear; attitude by
/// quaternion slerp; a truth epoch within 1 ns is taken as is) and evaluates
/// the solution epochs from from_s on. Both tables need io::nav_columns();
/// sigmas (io::nav_sigma_columns()) and covariances (io::covariance_columns())
/// are used when present. Throws std::invalid_argument if a table lacks the
/// standard columns or has only part of the covariance columns, and
/// std::runtime_error if no solution epoch can be evaluated.
EvalResult evaluate(const io::NavTable& truth, const io::NavTable& solution, double from_s);

/// The result as one JSON object: from_s, epochs, outside_truth, components
/// {name: {rms, max_abs, normalised_rms}}, nees {position, velocity,
/// attitude: {mean, fraction_in_band, epochs}} (null without covariance);
/// values that do not exist are null.
std::string to_json(const EvalResult& r);

/// The result as a text table for the terminal.
std::string format_table(const EvalResult& r);

}  // namespace navd::post

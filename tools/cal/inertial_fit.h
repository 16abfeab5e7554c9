// Equations 2 and 3 of Lorga et al. (sec. 3.1) fitted per axis to table
// positions (mean volts against the true specific force or rate), side by
// side with the manufacturer's scale-and-bias model, reporting the condition
// number, the standard error of every coefficient and the coefficients the
// positions cannot separate (fixed at zero). A position whose residual is an
// outlier (more than kPositionOutlierSigmas robust sigmas on an axis) is left
// out and named, and the fit repeated once.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "drivers/imu/calibration.h"
#include "tools/cal/linear_fit.h"
#include "tools/cal/positions.h"

namespace navd::cal {

constexpr double kPositionOutlierSigmas = 8.0;

enum class Sensor { Accel, Gyro };

struct AxisResult {
  LinearFit paper;  // equation 2 (12 terms) or 3 (9 terms), in file term order
  LinearFit mfr;    // C0, C1
};

struct InertialResult {
  Sensor sensor = Sensor::Accel;
  std::vector<Position> positions;  // those fitted
  std::vector<Position> left_out;   // outlier positions
  std::array<AxisResult, 3> axes;
  std::vector<std::string> messages;  // what was fixed, rejected or left out
};

/// The paper's term numbers of the sensor's model and their names "C0".."C11".
std::vector<int> model_terms(Sensor s);
std::vector<std::string> term_names(Sensor s);

/// Fits both models to the positions (truth filled in). Throws
/// std::invalid_argument naming the axis and what is missing: too few
/// positions, or an axis' bias or scale not identifiable (a degenerate set).
InertialResult fit_inertial(std::vector<Position> positions, Sensor sensor);

/// The fits as the calibration file's [paper.*] and [manufacturer.*] entries.
void store(const InertialResult& r, drv::ImuCalibration& cal);

/// The report: per axis coefficients with standard errors, fixed terms,
/// condition number, residual RMS of both models; residuals per position.
std::string describe(const InertialResult& r);

}  // namespace navd::cal

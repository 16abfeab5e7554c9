// `navtool cal thermal` (Lorga et al., sec. 3.1, Fig. 2): from thermal-chamber
// cycles at rest at a known attitude, the output error of every axis against
// temperature as a polynomial e(T) = c0 + sum_k c_k (T - T_ref)^k (third
// order for the accelerometers, first for the gyros by default), fitted to
// all samples and to the heating and the cooling parts separately; their
// largest difference over the common temperature range is the hysteresis.
// The error is the calibrated output (the file's polynomials) minus the true
// specific force at that attitude, and for the gyros minus their mean (the
// Earth rate they sense depends on the unknown heading: c0 absorbs it).
// c1..ck go to the file's [thermal] rows (core/thermal_model.h's form and
// sign); c0 is reported, not written: it belongs to the bias.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/geodetic.h"
#include "drivers/imu/calibration.h"
#include "tools/cal/linear_fit.h"

namespace navd::cal {

/// Samples changing temperature slower than this (degC/min) are neither heating nor cooling.
constexpr double kThermalRateThreshold_C_per_min = 0.1;

struct ThermalOptions {
  Geodetic site;
  double roll_rad = 0.0, pitch_rad = 0.0;
  int accel_order = 3, gyro_order = 1;
  double reference_C = 20.0;
  bool manufacturer = false;  // convert with the scale-and-bias model
};

struct ThermalAxis {
  LinearFit all, heating, cooling;
  double hysteresis = 0.0, hysteresis_at_C = 0.0;  // largest |heating - cooling|
};

struct ThermalResult {
  ThermalOptions options;
  std::array<ThermalAxis, 3> accel, gyro;
  int samples = 0, heating = 0, cooling = 0;
  double T_min_C = 0.0, T_max_C = 0.0;
  // Per sample, for the plots: the temperature, +1 heating / -1 cooling / 0,
  // and the output errors before the thermal model (after: all.residual).
  std::vector<double> temp_C;
  std::vector<int> phase;
  std::array<std::vector<double>, 3> accel_error_mps2, gyro_error_radps;
};

/// e(T) of a fit at T - T_ref.
double thermal_poly(const LinearFit& f, double dT_C);

/// Throws std::invalid_argument (too few samples, a temperature range too
/// small for the order, no heating or no cooling part) or io::FormatError.
ThermalResult fit_thermal(const std::string& thermal_csv, const drv::ImuCalibration& cal,
                          const ThermalOptions& options);

/// Writes c1..ck of the fits to all samples into cal's thermal models.
void store(const ThermalResult& r, drv::ImuCalibration& cal);

std::string describe(const ThermalResult& r);

}  // namespace navd::cal

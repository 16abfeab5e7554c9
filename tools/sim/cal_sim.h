// The calibration scenarios of `navtool sim` (docs/simulator.md): the inputs of
// `navtool cal` (docs/calibration.md) from known coefficients, each with a
// held-back check file of other positions or samples that carries the truth.
//
//   cal-tilt    tilt.csv: 50 positions x 1000 samples spread over the sphere of
//               gravity directions, the table's attitude known to 0.25 arcmin
//               (the paper's), 100 uV noise; tilt_check.csv: 20 other
//               positions with true_f_{x,y,z}_mps2.
//   cal-turn    turn.csv: each axis up, both ways, 0 to 300 deg/s (19 rates x 3
//               axes x 200 samples); turn_check.csv with true_w_{x,y,z}_radps.
//   cal-thermal thermal.csv: three chamber cycles -40..+40 C at rest, the
//               sensor lagging the measured temperature (hysteresis).
//   cal-mag     mag.csv: the magnetometer turned through random 3-D attitudes;
//               mag_check.csv with true_B_{x,y,z}_nT.
//   cal-mag-car mag.csv: a car driven in circles both ways with roll and pitch
//               of a few degrees; mag_check.csv another such drive.
// The mag files carry roll_deg, pitch_deg and heading_deg (the truth) as the
// heading reference `navtool cal mag` reports against. Every scenario writes
// DIR/true_calibration.toml (the IMU's true coefficients; for the magnetometer
// its [mag] keys) for the user to compare.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/geodetic.h"
#include "drivers/imu/calibration.h"

namespace navd::sim {

/// The simulated IMU's true calibration: equation 2 and 3 coefficients with
/// the multiplexed ADC's cross-coupling (C5, C7 of a few percent) and
/// nonlinearity, thermal coefficients of the paper's orders. The gyro
/// cross products C9-C11 are zero: a single-axis turn table cannot excite them.
drv::ImuCalibration true_imu_calibration();

/// The site of the calibration scenarios (the van's: 52 N, 4.37 E, 45 m).
Geodetic calibration_site();
/// Their date (decimal year) for the magnetic model.
double calibration_decimal_year();

std::vector<std::string> calibration_scenario_names();
bool is_calibration_scenario(const std::string& name);

/// Writes the files of scenario `name` into dir (created). Returns a
/// one-paragraph summary. Throws std::invalid_argument for an unknown name.
/// The IMU scenarios simulate `card` when given (e.g. the ADC card of a
/// simulated drive, for its own tilt and turn tables), else
/// true_imu_calibration().
std::string simulate_calibration(const std::string& name, std::uint64_t seed, const std::string& dir,
                                 const drv::ImuCalibration* card = nullptr);

}  // namespace navd::sim

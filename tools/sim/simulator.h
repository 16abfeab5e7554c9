// `navtool sim` as a library call: the true trajectory of a scenario sampled
// at the sensor epochs, the simulated IMU, GPS and magnetometer data, the
// true sensor errors over time, and the navd config that describes the
// simulated sensors (config/config_loader.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/config_loader.h"
#include "drivers/imu/calibration.h"
#include "filter/imu_error_model.h"
#include "core/samples.h"
#include "filter/strapdown.h"
#include "runtime/run_inputs.h"
#include "tools/sim/drawn_parameters.h"
#include "tools/sim/scenario.h"

namespace navd::sim {

/// The true sensor errors at one IMU epoch.
struct SensorTruth {
  std::int64_t t_ns = 0;
  ImuErrors errors;  // b_a_mps2: total accelerometer bias, thermal part included
  Eigen::Vector3d temp_a_C = Eigen::Vector3d::Zero();
};

struct Simulation {
  Scenario scenario;
  std::uint64_t seed = 0;
  double duration_s = 0.0;
  std::vector<ImuSample> imu;
  std::vector<GpsSample> gps;
  std::vector<MagSample> mag;
  std::vector<NavState> truth;            // IMU centre at every IMU epoch
  std::vector<SensorTruth> sensor_truth;  // every IMU epoch decimated to ~kSensorTruthRate_hz
  Eigen::Vector3d mag_model_error_n_nT = Eigen::Vector3d::Zero();
  // Matches the simulated sensors: their noise levels (the nominal ones in
  // error-free mode, so a filter can run on the data), the true lever arm,
  // magnetometer mounting and calibration, thermal model and date.
  NavdConfig config;
  // The simulated ADC card's calibration (DIR/calibration.toml), which the
  // config's [imu.device] names.
  drv::ImuCalibration imu_calibration;
  // Everything else the run drew (DIR/truth_params.json).
  DrawnParameters drawn;
};

/// Rate at which Simulation::sensor_truth is kept (the errors change slowly).
constexpr double kSensorTruthRate_hz = 10.0;

/// Runs the scenario over duration_s (<= 0: the scenario's duration, which
/// defaults to its motion's length). The same scenario and seed give the same
/// result. Throws std::runtime_error if the magnetic model cannot be loaded.
Simulation simulate(const Scenario& scenario, std::uint64_t seed, double duration_s = 0.0);

/// The simulated sensor data as a run's inputs (what `navtool run` reads
/// back from the files `navtool sim` writes).
runtime::RunInputs run_inputs_of(const Simulation& sim);

/// One paragraph describing what was simulated.
std::string summary(const Simulation& sim);

}  // namespace navd::sim

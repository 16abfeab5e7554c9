// Writes a Simulation as the files of docs/formats.md: imu.csv, gps.csv,
// mag.csv, truth.csv, truth_sensors.csv, navd.toml (docs/config.md), the
// ADC card's calibration.toml (docs/calibration.md) and the same drive as the
// transports would have recorded it, raw.navlog (docs/navlog.md).
#pragma once

#include <string>
#include <vector>

#include "io/nav_table.h"
#include "tools/sim/simulator.h"

namespace navd::sim {

/// The columns of truth_sensors.csv: t_s, the total accelerometer biases
/// (bias_a{x,y,z}_mps2), gyro biases (bias_g{x,y,z}_radps), accelerometer
/// scale deviations and non-orthogonality, gyro scale deviations and
/// misalignments (dimensionless, the order of filter/imu_error_model.h), and
/// the true accelerometer temperatures temp_a{x,y,z}_C.
const std::vector<std::string>& truth_sensor_columns();

/// The truth as truth.csv holds it: the IMU centre's position, NED velocity
/// and body attitude in degrees at every truth epoch.
io::NavTable truth_table(const std::vector<NavState>& truth);

/// Creates DIR (and parents) and writes all files into it; throws
/// std::runtime_error naming the file that could not be written.
void write_simulation(const Simulation& sim, const std::string& dir);

}  // namespace navd::sim

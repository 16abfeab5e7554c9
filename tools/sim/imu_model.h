// The simulated IMU: equation 1 (filter/imu_error_model.h) applied to the
// true specific force and body rate, with
//   b_a(t) = b_a,turn-on + b_a,GM(t) + b_T(T(t)),   b_g(t) = b_g,turn-on + b_g,GM(t),
// first-order Gauss-Markov bias instability (exact discretisation), white
// noise of sigma ARW/sqrt(dt) and VRW/sqrt(dt) per sample, the thermal bias
// of core/thermal_model.h at the true temperature, and temperature-sensor
// readings (true temperature plus white noise).
#pragma once

#include <cstdint>

#include "filter/imu_error_model.h"
#include "core/samples.h"
#include "core/thermal_model.h"
#include "tools/sim/random.h"
#include "tools/sim/scenario.h"
#include "tools/sim/trajectory.h"

namespace navd::sim {

class ImuModel {
 public:
  /// perfect: no errors and no noise (the temperature still follows its profile).
  ImuModel(const ImuLevels& levels, const TemperatureLevels& temperature, bool perfect,
           std::uint64_t seed);

  /// The rate sample at truth.t_s (with temperatures). Call at increasing times.
  ImuSample sample(const TruthState& truth);

  /// True errors of the last sample: b_a_mps2 is the total accelerometer bias
  /// (turn-on + instability + thermal).
  const ImuErrors& errors() const { return errors_; }
  /// True accelerometer temperatures of the last sample (deg C).
  const Eigen::Vector3d& temperature_C() const { return temp_C_; }
  /// The thermal model the simulation uses (order 3, or 0 when it is all zero).
  const ThermalModel& thermal() const { return thermal_; }

  /// True temperature (all axes) at time t_s.
  double true_temperature_C(double t_s) const;

 private:
  ImuLevels levels_;
  TemperatureLevels temperature_;
  ThermalModel thermal_;
  Normal normal_;
  ImuErrors errors_;
  Eigen::Vector3d b_a_turn_on_, b_g_turn_on_;
  Eigen::Vector3d b_a_gm_, b_g_gm_;
  Eigen::Vector3d temp_C_ = Eigen::Vector3d::Zero();
  double last_t_s_ = 0.0;
  bool first_ = true;
};

}  // namespace navd::sim

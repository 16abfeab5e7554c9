// The simulated IMU: equation 1 (filter/imu_error_model.h) applied to the
// true specific force and body rate, with
//   b_a(t) = b_a,turn-on + b_a,BI(t) + b_T(T(t)),   b_g(t) = b_g,turn-on + b_g,BI(t),
// bias instability BI a first-order Gauss-Markov process (exact
// discretisation) or flicker noise (flicker.h), white noise of sigma
// ARW/sqrt(dt) and VRW/sqrt(dt) per sample, the thermal bias of
// core/thermal_model.h at the true temperature, and temperature-sensor
// readings (true temperature plus white noise). The rough effects
// (rough_levels.h): gyro g-sensitivity w += G f, engine and road vibration
// (vibration.h) and increments instead of rates.
#pragma once

#include <cstdint>
#include <memory>

#include "filter/imu_error_model.h"
#include "core/samples.h"
#include "core/thermal_model.h"
#include "tools/sim/flicker.h"
#include "tools/sim/random.h"
#include "tools/sim/scenario.h"
#include "tools/sim/trajectory.h"
#include "tools/sim/vibration.h"

namespace navd::sim {

/// What the part senses for one sample: the true rate and specific force at
/// the sampling instant, or their means over the sample interval [t0, t1].
struct ImuInput {
  std::int64_t stamp_ns = 0;  // the time stamp the sample gets
  double t_s = 0.0;           // when it was taken (true time)
  double t0_s = 0.0, t1_s = 0.0;  // the interval it averages (t0 == t1: an instant)
  Eigen::Vector3d w_ib_b_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d f_b_mps2 = Eigen::Vector3d::Zero();
  double speed_mps = 0.0;  // for the road noise
};

/// The instant input of a truth state, stamped with its own time.
ImuInput instant_input(const TruthState& truth);

class ImuModel {
 public:
  /// perfect: no errors and no noise (the temperature still follows its profile).
  ImuModel(const ImuLevels& levels, const TemperatureLevels& temperature, bool perfect,
           std::uint64_t seed, const MemsLevels& mems = {}, const VibrationLevels& vibration = {});

  /// The sample (with temperatures). Call at increasing times.
  ImuSample sample(const ImuInput& in);
  /// The instant sample at truth.t_s, stamped with that time.
  ImuSample sample(const TruthState& truth) { return sample(instant_input(truth)); }

  /// True errors of the last sample: b_a_mps2 is the total accelerometer bias
  /// (turn-on + instability + thermal).
  const ImuErrors& errors() const { return errors_; }
  /// The turn-on biases and the equation-1 terms drawn for the run.
  ImuErrors turn_on() const;
  /// The gyro g-sensitivity drawn for the run (rad/s per m/s^2).
  const Eigen::Matrix3d& g_sensitivity() const { return G_; }
  /// The vibration drawn for the run (nullptr without vibration).
  const Vibration* vibration() const { return vibration_.get(); }
  /// True accelerometer temperatures of the last sample (deg C).
  const Eigen::Vector3d& temperature_C() const { return temp_C_; }
  /// The thermal model the simulation uses (order 3, or 0 when it is all zero).
  const ThermalModel& thermal() const { return thermal_; }

  /// True temperature (all axes) at time t_s.
  double true_temperature_C(double t_s) const;

 private:
  ImuLevels levels_;
  TemperatureLevels temperature_;
  MemsLevels mems_;
  ThermalModel thermal_;
  Normal normal_;
  Normal flicker_normal_;
  ImuErrors errors_;
  Eigen::Vector3d b_a_turn_on_, b_g_turn_on_;
  Eigen::Vector3d b_a_gm_, b_g_gm_;
  std::unique_ptr<FlickerNoise> b_a_flicker_, b_g_flicker_;
  Eigen::Matrix3d G_ = Eigen::Matrix3d::Zero();
  bool has_G_ = false;
  std::unique_ptr<Vibration> vibration_;
  Eigen::Vector3d temp_C_ = Eigen::Vector3d::Zero();
  double last_t_s_ = 0.0;
  bool first_ = true;
};

}  // namespace navd::sim

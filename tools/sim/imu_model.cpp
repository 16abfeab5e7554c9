#include "tools/sim/imu_model.h"

#include <cmath>

namespace navd::sim {
namespace {
enum Stream : std::uint32_t { kImuStream = 1, kFlickerStream = 7, kGSensitivityStream = 8 };
}  // namespace

ImuInput instant_input(const TruthState& truth) {
  ImuInput in;
  in.stamp_ns = s_to_ns(truth.t_s);
  in.t_s = in.t0_s = in.t1_s = truth.t_s;
  in.w_ib_b_radps = truth.w_ib_b_radps();
  in.f_b_mps2 = truth.f_b_mps2();
  in.speed_mps = truth.v_n0_mps.norm();
  return in;
}

ImuModel::ImuModel(const ImuLevels& levels, const TemperatureLevels& temperature, bool perfect,
                   std::uint64_t seed, const MemsLevels& mems, const VibrationLevels& vibration)
    : levels_(levels),
      temperature_(temperature),
      mems_(mems),
      normal_(seed, kImuStream),
      flicker_normal_(seed, kFlickerStream) {
  if (perfect) {
    levels_.gyro_bias_radps = levels_.accel_bias_mps2 = 0.0;
    levels_.gyro_bias_instability_radps = levels_.accel_bias_instability_mps2 = 0.0;
    levels_.gyro_arw_rad_per_sqrts = levels_.accel_vrw_mps_per_sqrts = 0.0;
    levels_.accel_scale_sigma = levels_.accel_nonorth_sigma = 0.0;
    levels_.gyro_scale_sigma = levels_.gyro_misalign_sigma = 0.0;
    mems_.gyro_g_sensitivity_radps_per_mps2 = 0.0;
    temperature_.accel_coeff.setZero();
    temperature_.sensor_sigma_C = 0.0;
  }
  thermal_.T_ref_C = temperature_.reference_C;
  thermal_.order = temperature_.accel_coeff.isZero() ? 0 : 3;
  thermal_.c = temperature_.accel_coeff;

  // Draw order is fixed: turn-on biases, equation-1 terms, instability states.
  b_a_turn_on_ = normal_.vector3(levels_.accel_bias_mps2);
  b_g_turn_on_ = normal_.vector3(levels_.gyro_bias_radps);
  errors_.s_a = normal_.vector3(levels_.accel_scale_sigma);
  errors_.n_a = normal_.vector3(levels_.accel_nonorth_sigma);
  errors_.s_g = normal_.vector3(levels_.gyro_scale_sigma);
  for (int i = 0; i < 6; ++i) errors_.a_g(i) = normal_(levels_.gyro_misalign_sigma);
  if (mems_.flicker_bias) {
    b_a_gm_.setZero();
    b_g_gm_.setZero();
    b_a_flicker_ = std::make_unique<FlickerNoise>(levels_.accel_bias_instability_mps2, flicker_normal_);
    b_g_flicker_ = std::make_unique<FlickerNoise>(levels_.gyro_bias_instability_radps, flicker_normal_);
  } else {
    b_a_gm_ = normal_.vector3(levels_.accel_bias_instability_mps2);
    b_g_gm_ = normal_.vector3(levels_.gyro_bias_instability_radps);
  }
  if (mems_.gyro_g_sensitivity_radps_per_mps2 > 0.0) {
    Normal g(seed, kGSensitivityStream);
    for (int i = 0; i < 9; ++i) G_(i / 3, i % 3) = g(mems_.gyro_g_sensitivity_radps_per_mps2);
    has_G_ = true;
  }
  if (!perfect && vibration.any()) vibration_ = std::make_unique<Vibration>(vibration, levels_.rate_hz, seed);
}

ImuErrors ImuModel::turn_on() const {
  ImuErrors e = errors_;
  e.b_a_mps2 = b_a_turn_on_;
  e.b_g_radps = b_g_turn_on_;
  return e;
}

double ImuModel::true_temperature_C(double t_s) const {
  return temperature_.initial_C +
         temperature_.warmup_C * (1.0 - std::exp(-std::max(t_s, 0.0) / temperature_.warmup_tau_s));
}

ImuSample ImuModel::sample(const ImuInput& in) {
  const double interval_s = 1.0 / levels_.rate_hz;
  const double dt = first_ ? interval_s : in.t_s - last_t_s_;
  if (!first_) {
    if (mems_.flicker_bias) {
      b_a_flicker_->step(dt, flicker_normal_);
      b_g_flicker_->step(dt, flicker_normal_);
    } else {
      // Exact Gauss-Markov step: the steady-state sigma stays the configured one.
      const double phi = std::exp(-dt / levels_.bias_tau_s);
      const double q = std::sqrt(1.0 - phi * phi);
      b_a_gm_ = phi * b_a_gm_ + normal_.vector3(q * levels_.accel_bias_instability_mps2);
      b_g_gm_ = phi * b_g_gm_ + normal_.vector3(q * levels_.gyro_bias_instability_radps);
    }
  }
  first_ = false;
  last_t_s_ = in.t_s;

  temp_C_.setConstant(true_temperature_C(in.t_s));
  errors_.b_a_mps2 = b_a_turn_on_ + b_a_gm_ + thermal_.bias(temp_C_);
  errors_.b_g_radps = b_g_turn_on_ + b_g_gm_;
  if (mems_.flicker_bias) {
    errors_.b_a_mps2 += b_a_flicker_->value();
    errors_.b_g_radps += b_g_flicker_->value();
  }

  // The white noise belongs to the part's own interval, also after a dropped sample.
  const double sqrt_dt = std::sqrt(dt > 1.5 * interval_s ? interval_s : dt);
  ImuSample s;
  s.t_ns = in.stamp_ns;
  s.increments = false;
  s.w_ib_b_radps = apply_gyro_errors(errors_, in.w_ib_b_radps) +
                   normal_.vector3(levels_.gyro_arw_rad_per_sqrts / sqrt_dt);
  s.f_b_mps2 = apply_accel_errors(errors_, in.f_b_mps2) +
               normal_.vector3(levels_.accel_vrw_mps_per_sqrts / sqrt_dt);
  s.has_temperature = true;
  s.temp_a_C = temp_C_ + normal_.vector3(temperature_.sensor_sigma_C);
  if (has_G_) s.w_ib_b_radps += G_ * in.f_b_mps2;
  if (vibration_) {
    const Eigen::Matrix<double, 6, 1> v = vibration_->engine(in.t0_s, in.t1_s) + vibration_->road(in.speed_mps);
    s.w_ib_b_radps += v.head<3>();
    s.f_b_mps2 += v.tail<3>();
  }
  if (mems_.increments) {
    s.increments = true;
    s.w_ib_b_radps *= interval_s;
    s.f_b_mps2 *= interval_s;
  }
  return s;
}

}  // namespace navd::sim

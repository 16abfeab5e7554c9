#include "tools/sim/imu_model.h"

#include <cmath>

namespace navd::sim {
namespace {
enum Stream : std::uint32_t { kImuStream = 1 };
}  // namespace

ImuModel::ImuModel(const ImuLevels& levels, const TemperatureLevels& temperature, bool perfect,
                   std::uint64_t seed)
    : levels_(levels), temperature_(temperature), normal_(seed, kImuStream) {
  if (perfect) {
    levels_.gyro_bias_radps = levels_.accel_bias_mps2 = 0.0;
    levels_.gyro_bias_instability_radps = levels_.accel_bias_instability_mps2 = 0.0;
    levels_.gyro_arw_rad_per_sqrts = levels_.accel_vrw_mps_per_sqrts = 0.0;
    levels_.accel_scale_sigma = levels_.accel_nonorth_sigma = 0.0;
    levels_.gyro_scale_sigma = levels_.gyro_misalign_sigma = 0.0;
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
  b_a_gm_ = normal_.vector3(levels_.accel_bias_instability_mps2);
  b_g_gm_ = normal_.vector3(levels_.gyro_bias_instability_radps);
}

double ImuModel::true_temperature_C(double t_s) const {
  return temperature_.initial_C +
         temperature_.warmup_C * (1.0 - std::exp(-std::max(t_s, 0.0) / temperature_.warmup_tau_s));
}

ImuSample ImuModel::sample(const TruthState& truth) {
  const double dt = first_ ? 1.0 / levels_.rate_hz : truth.t_s - last_t_s_;
  if (!first_) {
    // Exact Gauss-Markov step: the steady-state sigma stays the configured one.
    const double phi = std::exp(-dt / levels_.bias_tau_s);
    const double q = std::sqrt(1.0 - phi * phi);
    b_a_gm_ = phi * b_a_gm_ + normal_.vector3(q * levels_.accel_bias_instability_mps2);
    b_g_gm_ = phi * b_g_gm_ + normal_.vector3(q * levels_.gyro_bias_instability_radps);
  }
  first_ = false;
  last_t_s_ = truth.t_s;

  temp_C_.setConstant(true_temperature_C(truth.t_s));
  errors_.b_a_mps2 = b_a_turn_on_ + b_a_gm_ + thermal_.bias(temp_C_);
  errors_.b_g_radps = b_g_turn_on_ + b_g_gm_;

  const double sqrt_dt = std::sqrt(dt);
  ImuSample s;
  s.t_ns = s_to_ns(truth.t_s);
  s.increments = false;
  s.w_ib_b_radps = apply_gyro_errors(errors_, truth.w_ib_b_radps()) +
                   normal_.vector3(levels_.gyro_arw_rad_per_sqrts / sqrt_dt);
  s.f_b_mps2 = apply_accel_errors(errors_, truth.f_b_mps2()) +
               normal_.vector3(levels_.accel_vrw_mps_per_sqrts / sqrt_dt);
  s.has_temperature = true;
  s.temp_a_C = temp_C_ + normal_.vector3(temperature_.sensor_sigma_C);
  return s;
}

}  // namespace navd::sim

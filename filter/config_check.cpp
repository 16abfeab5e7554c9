#include "filter/config_check.h"

#include <cmath>

namespace navd {
namespace {

struct Rule {
  const char* key;
  const char* reason;
  bool (*ok)(const FilterConfig&);
};

// In config-file order (docs/config.md).
const Rule kRules[] = {
    {"imu.rate_hz", "must be positive", [](const FilterConfig& c) { return c.imu.rate_hz > 0.0; }},
    {"imu.gyro_arw_deg_per_sqrt_h", "must be positive (the covariance would be singular)",
     [](const FilterConfig& c) { return c.imu.gyro_arw_rad_per_sqrts > 0.0; }},
    {"imu.accel_vrw_mps_per_sqrt_h", "must be positive (the covariance would be singular)",
     [](const FilterConfig& c) { return c.imu.accel_vrw_mps_per_sqrts > 0.0; }},
    {"imu.bias_tau_s", "must be positive", [](const FilterConfig& c) { return c.imu.bias_tau_s > 0.0; }},
    {"imu.temp_sensor_sigma_C", "must be positive",
     [](const FilterConfig& c) { return c.imu.temp_sensor_sigma_C > 0.0; }},
    {"imu.max_gap_s", "must be positive", [](const FilterConfig& c) { return c.imu.max_gap_s > 0.0; }},
    {"imu.thermal.accel_coeff_mps2", "polynomial order must be 0 to 3",
     [](const FilterConfig& c) { return c.imu.thermal.order >= 0 && c.imu.thermal.order <= ThermalModel::kMaxOrder; }},
    {"states.accel_temp", "the temperature states need a thermal model ([imu.thermal] accel_coeff_mps2)",
     [](const FilterConfig& c) { return !c.states.accel_temp || c.imu.thermal.order > 0; }},
    {"gps.gate_probability", "must be between 0 and 1",
     [](const FilterConfig& c) { return c.gps.gate_probability > 0.0 && c.gps.gate_probability < 1.0; }},
    {"gps.sigma_scale_max", "must be at least 1", [](const FilterConfig& c) { return c.gps.sigma_scale_max >= 1.0; }},
    {"gps.sigma_scale_max_rtk", "must be at least 1",
     [](const FilterConfig& c) { return c.gps.sigma_scale_max_rtk >= 1.0; }},
    {"gps.noise_scale_max", "must be at least 1", [](const FilterConfig& c) { return c.gps.noise_scale_max >= 1.0; }},
    {"gps.consistency_window", "must be >= 0", [](const FilterConfig& c) { return c.gps.consistency_window >= 0; }},
    {"gps.inflate_after_rejections", "must be >= 0",
     [](const FilterConfig& c) { return c.gps.inflate_after_rejections >= 0; }},
    {"mag.sigma_nT", "must be positive", [](const FilterConfig& c) { return c.mag.sigma_nT > 0.0; }},
    {"mag.heading_sigma_deg", "must be positive", [](const FilterConfig& c) { return c.mag.heading_sigma_rad > 0.0; }},
    {"mag.soft_iron", "must be invertible",
     [](const FilterConfig& c) { return std::fabs(c.mag.soft_iron.determinant()) > 1e-6; }},
    // At or above the gate it never acts (the gate rejects first): a config
    // or a recording's header from before the key, with the old gate
    // 0.9999, keeps the old behaviour instead of being refused.
    {"gps.huber_probability", "must be 0 (off) or between 0 and 1",
     [](const FilterConfig& c) { return c.gps.huber_probability >= 0.0 && c.gps.huber_probability < 1.0; }},
    {"mag.gate_probability", "must be between 0 and 1",
     [](const FilterConfig& c) { return c.mag.gate_probability > 0.0 && c.mag.gate_probability < 1.0; }},
    {"mag.fuse_rate_hz", "must be positive", [](const FilterConfig& c) { return c.mag.fuse_rate_hz > 0.0; }},
    {"constraints.zupt_sigma_mps", "must be positive",
     [](const FilterConfig& c) { return c.constraints.zupt_sigma_mps > 0.0; }},
    {"constraints.zaru_sigma_deg_per_h", "must be positive",
     [](const FilterConfig& c) { return c.constraints.zaru_sigma_radps > 0.0; }},
    {"constraints.nhc_sigma_mps", "must be positive",
     [](const FilterConfig& c) { return c.constraints.nhc_sigma_mps > 0.0; }},
    {"constraints.nhc_rate_hz", "must be positive", [](const FilterConfig& c) { return c.constraints.nhc_rate_hz > 0.0; }},
    {"constraints.nhc_gate_probability", "must be between 0 and 1",
     [](const FilterConfig& c) {
       return c.constraints.nhc_gate_probability > 0.0 && c.constraints.nhc_gate_probability < 1.0;
     }},
    {"constraints.zupt_gate_probability", "must be between 0 and 1",
     [](const FilterConfig& c) {
       return c.constraints.zupt_gate_probability > 0.0 && c.constraints.zupt_gate_probability < 1.0;
     }},
    {"constraints.static_window_s", "must span at least 2 IMU samples (static_window_s * imu.rate_hz >= 2)",
     [](const FilterConfig& c) { return std::lround(c.constraints.static_window_s * c.imu.rate_hz) >= 2; }},
    {"alignment.roll_pitch_sigma_deg", "must be positive",
     [](const FilterConfig& c) { return c.align.roll_pitch_sigma_rad > 0.0; }},
    {"alignment.heading_sigma_deg", "must be positive",
     [](const FilterConfig& c) { return c.align.heading_sigma_rad > 0.0; }},
    {"alignment.position_sigma_m", "must be positive",
     [](const FilterConfig& c) { return c.align.position_sigma_m > 0.0; }},
    {"alignment.velocity_sigma_mps", "must be positive",
     [](const FilterConfig& c) { return c.align.velocity_sigma_mps > 0.0; }},
    {"filter.max_iterations", "must be at least 1", [](const FilterConfig& c) { return c.filter.max_iterations >= 1; }},
    {"filter.convergence_tol", "must be >= 0", [](const FilterConfig& c) { return c.filter.convergence_tol >= 0.0; }},
    {"filter.delay_horizon_s", "must be between 0 and 5 s",
     [](const FilterConfig& c) {
       return c.filter.delay_horizon_s >= 0.0 && c.filter.delay_horizon_s <= kMaxDelayHorizon_s;
     }},
    {"output.rate_hz", "must be positive", [](const FilterConfig& c) { return c.filter.output_rate_hz > 0.0; }},
};

}  // namespace

std::vector<ConfigProblem> validate(const FilterConfig& c) {
  std::vector<ConfigProblem> problems;
  for (const Rule& r : kRules)
    if (!r.ok(c)) problems.push_back({r.key, r.reason});
  return problems;
}

std::vector<std::string> validated_keys() {
  std::vector<std::string> keys;
  for (const Rule& r : kRules) keys.emplace_back(r.key);
  return keys;
}

}  // namespace navd

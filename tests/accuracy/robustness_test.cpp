// Robustness to tuning: with every noise level of the configuration doubled
// (IMU noise densities and bias processes, temperature, magnetometer and
// constraint sigmas, the GPS sigma floor), the van drive's figures stay
// within 1.5 times the targets.
#include <gtest/gtest.h>

#include <iostream>

#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

void double_noise_levels(FilterConfig& f) {
  ImuConfig& i = f.imu;
  for (double* v : {&i.gyro_arw_rad_per_sqrts, &i.accel_vrw_mps_per_sqrts, &i.gyro_bias_process,
                    &i.accel_bias_process, &i.param_process, &i.temp_process_C_per_sqrts, &i.temp_sensor_sigma_C,
                    &f.mag.sigma_nT, &f.mag.heading_sigma_rad, &f.mag.bias_process_nT_per_sqrts,
                    &f.constraints.zupt_sigma_mps, &f.constraints.zaru_sigma_radps, &f.constraints.nhc_sigma_mps,
                    &f.gps.min_sigma_m})
    *v *= 2.0;
}

TEST(Robustness, DoubledNoiseLevelsKeepTheVanFiguresWithinOneAndAHalfTimesTheTargets) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("van"), 1);
  NavdConfig cfg = sim.config;
  double_noise_levels(cfg.filter);
  const Drive d = run_drive(sim, cfg, 120.0);
  std::cout << post::format_table(d.eval) << runtime::run_summary(d.run) << "\n";
  for (int i = 0; i < 9; ++i)
    EXPECT_LE(d.eval.stats[i].rms, 1.5 * kVanTargets[i]) << post::error_component_names()[i] << " RMS";
  EXPECT_EQ(d.run.counters.numerical_faults, 0);
}

}  // namespace
}  // namespace navd::test

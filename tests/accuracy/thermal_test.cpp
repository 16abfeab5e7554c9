// The thermal scenario (the van drive while the IMU warms by 30 C): with the
// accelerometer-temperature states on (the paper's 18 states, the filter
// compensating with its temperature estimate), the accelerometer-bias and
// roll/pitch errors are smaller than with them off and no compensation at all
// (15 states: the bias states alone must follow the thermal drift).
#include <gtest/gtest.h>

#include <iostream>

#include "core/units.h"
#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

struct ThermalFigures {
  double bias_rms_mps2 = 0.0;  // total accelerometer bias estimate vs truth, all axes
  double roll_pitch_rms_deg = 0.0;
};

ThermalFigures figures(const sim::Simulation& sim, const NavdConfig& cfg, const Drive& d, bool states_on) {
  const ThermalModel& m = cfg.filter.imu.thermal;
  const char* const b[] = {"bias_ax_mps2", "bias_ay_mps2", "bias_az_mps2"};
  const char* const T[] = {"temp_ax_C", "temp_ay_C", "temp_az_C"};
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t r = 0; r < d.solution.rows(); r += 200) {
    const double t = d.solution.t_s(r);
    if (t < 120.0) continue;
    Eigen::Vector3d est, temp;
    for (int i = 0; i < 3; ++i) est(i) = d.solution.value(r, b[i]);
    if (states_on) {
      for (int i = 0; i < 3; ++i) temp(i) = d.solution.value(r, T[i]);
      est += m.bias(temp);
    }
    sum += (est - sensor_truth_at(sim, t).errors.b_a_mps2).squaredNorm();
    n += 3;
  }
  const auto& s = d.eval.stats;
  return {std::sqrt(sum / n), std::sqrt(0.5 * (s[6].rms * s[6].rms + s[7].rms * s[7].rms))};
}

TEST(Thermal, TemperatureStatesReduceAccelerometerBiasAndTiltErrors) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("thermal"), 1);
  NavdConfig on = sim.config;
  ASSERT_TRUE(on.filter.states.accel_temp) << "the thermal scenario's config has the 18-state set";
  ASSERT_GT(on.filter.imu.thermal.order, 0);
  NavdConfig off = on;
  off.filter.states.accel_temp = false;
  off.filter.imu.thermal = ThermalModel{};  // 15 states, no compensation anywhere

  const Drive d_on = run_drive(sim, on, 120.0);
  const Drive d_off = run_drive(sim, off, 120.0);
  const ThermalFigures f_on = figures(sim, on, d_on, true);
  const ThermalFigures f_off = figures(sim, off, d_off, false);
  std::cout << "temperature states on:  accel bias error RMS " << f_on.bias_rms_mps2 / kMilliG_mps2
            << " mg, roll/pitch RMS " << f_on.roll_pitch_rms_deg << " deg\n"
            << "temperature states off: accel bias error RMS " << f_off.bias_rms_mps2 / kMilliG_mps2
            << " mg, roll/pitch RMS " << f_off.roll_pitch_rms_deg << " deg\n";
  EXPECT_LT(f_on.bias_rms_mps2, f_off.bias_rms_mps2);
  EXPECT_LT(f_on.roll_pitch_rms_deg, f_off.roll_pitch_rms_deg);
  EXPECT_EQ(d_on.run.thermal_compensated, 0u) << "with the states on, only the filter compensates";
}

}  // namespace
}  // namespace navd::test

// Thermal-chamber cycles: the thermal coefficients the simulator used come
// back from the fit to all samples, heating and cooling are fitted apart and
// the simulated sensor lag shows as hysteresis; navtool writes them into the
// calibration file's [thermal] rows, the orders configurable.
#include <gtest/gtest.h>

#include <fstream>

#include "drivers/imu/calibration_file.h"
#include "tests/cal/cal_fixtures.h"
#include "tools/cal/thermal_fit.h"
#include "tools/sim/cal_sim.h"

namespace navd::test {
namespace {

drv::ImuCalibration polynomials_only() {
  drv::ImuCalibration c = sim::true_imu_calibration();
  c.accel_thermal = c.gyro_thermal = ThermalModel{};
  return c;
}

TEST(Thermal, RecoversTheThermalCoefficientsAndShowsTheHysteresis) {
  cal::ThermalOptions o;
  o.site = sim::calibration_site();
  const cal::ThermalResult r =
      cal::fit_thermal(scenario_dir("cal-thermal") + "/thermal.csv", polynomials_only(), o);
  std::cout << cal::describe(r);
  const drv::ImuCalibration truth = sim::true_imu_calibration();
  EXPECT_GT(r.heating, 5000);
  EXPECT_GT(r.cooling, 5000);
  for (int i = 0; i < 3; ++i) {
    // The lag of the sensor behind the measured temperature is symmetric
    // between heating and cooling: the fit to all samples keeps the slope.
    EXPECT_NEAR(r.accel[i].all.c(1), truth.accel_thermal.c(i, 0),
                0.03 * std::abs(truth.accel_thermal.c(i, 0)));
    EXPECT_NEAR(r.gyro[i].all.c(1), truth.gyro_thermal.c(i, 0), 0.03 * std::abs(truth.gyro_thermal.c(i, 0)));
    // 120 s lag at 1.6 degC/min: the heating curve is about 3.2 degC behind
    // the measured temperature, the cooling one as much ahead, so they differ
    // by about 2 x 3.2 degC x the slope where the difference is largest.
    const double lag_C = 120.0 * 80.0 / 3000.0;
    const double expected =
        2.0 * lag_C *
        std::abs(truth.accel_thermal.slope(Eigen::Vector3d::Constant(r.accel[i].hysteresis_at_C))(i));
    EXPECT_NEAR(r.accel[i].hysteresis, expected, 0.25 * expected) << "axis " << i;
    EXPECT_GT(r.accel[i].hysteresis, 5.0 * r.accel[i].heating.rms());
  }
}

TEST(Thermal, NavtoolWritesTheOrdersAsked) {
  const std::string d = out_dir("thermal");
  drv::write_calibration_file(polynomials_only(), d + "/base.toml");
  const CommandResult res =
      navtool("cal thermal --in " + scenario_dir("cal-thermal") + "/thermal.csv --cal " + d +
              "/base.toml --lat-deg 52 --lon-deg 4.37 --h-m 45 "
              "--accel-order 2 --gyro-order 1 --plot " + d + "/plots --out " +
              d + "/cal.toml");
  ASSERT_EQ(res.status, 0) << res.output;
  EXPECT_NE(res.output.find("hysteresis"), std::string::npos);
  for (const char* png : {"/plots/thermal_accel.png", "/plots/thermal_gyro.png"}) {
    std::ifstream in(d + png, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG") << "--plot writes " << png;
  }
  const drv::ImuCalibration c = drv::read_calibration(d + "/cal.toml");
  EXPECT_EQ(c.accel_thermal.order, 2);
  EXPECT_EQ(c.gyro_thermal.order, 1);
  EXPECT_EQ(c.accel[0].c, polynomials_only().accel[0].c) << "the polynomials are kept";
}

}  // namespace
}  // namespace navd::test

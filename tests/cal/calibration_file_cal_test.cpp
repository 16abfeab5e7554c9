// The calibration file as the procedures build it: one sensor at a time (the
// tilt table before the turn table) reads back and the decoder refuses it
// with a message naming what is missing; a non-finite coefficient is never
// written; the magnetometer file's [mag] keys reach navtool run and navd.toml.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "config/config_loader.h"
#include "drivers/imu/adc_config.h"
#include "drivers/imu/calibration_file.h"
#include "tests/cal/cal_fixtures.h"
#include "tools/cal/mag_cal_file.h"
#include "tools/sim/cal_sim.h"

namespace navd::test {
namespace {

TEST(CalibrationFileCal, AccelerometersAloneReadBackAndTheDecoderNamesTheMissingGyros) {
  drv::ImuCalibration c = sim::true_imu_calibration();
  c.gyro = {};
  std::ostringstream s;
  drv::write_calibration(c, s);
  EXPECT_EQ(s.str().find("[paper.gyro"), std::string::npos);
  const drv::ImuCalibration r = drv::parse_calibration(s.str(), "accel_only.toml");
  EXPECT_EQ(r.accel[2].c, c.accel[2].c);
  EXPECT_TRUE(r.gyro[0].c.empty());
  try {
    drv::ImuCalibrator cal(r, drv::AdcImuConfig{});
    FAIL() << "a calibration without gyros was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no [paper.gyro]"), std::string::npos) << e.what();
  }
}

TEST(CalibrationFileCal, ANonFiniteCoefficientIsNeverWritten) {
  const std::string d = out_dir("nan_write");
  drv::ImuCalibration c = sim::true_imu_calibration();
  drv::write_calibration_file(c, d + "/cal.toml");
  c.accel[1].c[4] = NAN;
  EXPECT_THROW(drv::write_calibration_file(c, d + "/cal.toml"), std::invalid_argument);
  EXPECT_EQ(drv::read_calibration(d + "/cal.toml").accel[1].c[4], sim::true_imu_calibration().accel[1].c[4])
      << "the file on disk is left as it was";
}

TEST(CalibrationFileCal, TheMagnetometerResultLoadsIntoNavtoolRunAndNavdToml) {
  const std::string d = out_dir("mag_load"), s = scenario_dir("cal-mag");
  ASSERT_EQ(navtool("cal mag --in " + s + "/mag.csv --field-nT 49000 --out " + d + "/mag.toml").status, 0);
  const cal::MagCalibration m = cal::read_mag_calibration(d + "/mag.toml");
  { std::ofstream(d + "/navd.toml") << "[mag]\nsigma_nT = 150.0\n"; }
  const CommandResult merge = navtool("cal merge --config " + d + "/navd.toml --mag-cal " + d +
                                      "/mag.toml --out " + d + "/merged.toml");
  ASSERT_EQ(merge.status, 0) << merge.output;
  const NavdConfig cfg = load_config(d + "/merged.toml");
  EXPECT_LT((cfg.filter.mag.hard_iron_nT - m.hard_iron_nT).norm(), 1e-6);
  EXPECT_LT((cfg.filter.mag.soft_iron - m.soft_iron).norm(), 1e-12);
  EXPECT_EQ(cfg.filter.mag.sigma_nT, 150.0) << "the rest of the config is kept";
  // The [mag] table pastes into a config as it is.
  std::ifstream in(d + "/mag.toml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string t = text.str();
  const NavdConfig pasted = parse_config(t.substr(0, t.find("[mag_fit]")), "pasted");
  EXPECT_LT((pasted.filter.mag.soft_iron - m.soft_iron).norm(), 1e-12);
}

}  // namespace
}  // namespace navd::test

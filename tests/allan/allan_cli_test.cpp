// `navtool allan` as a user runs it: on the imu.csv of a simulated static
// recording it prints the fitted values and the [imu] keys (with the static
// window's white noise when asked), writes the plot, and names a bad file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "tests/support/process.h"
#include "tests/support/temp_dir.h"

namespace navd::test {
namespace {

using ::testing::HasSubstr;

// The number after "KEY = " in the output.
double key_value(const std::string& out, const std::string& key) {
  std::smatch m;
  if (!std::regex_search(out, m, std::regex(key + " = ([0-9.eE+-]+)"))) return -1.0;
  return std::stod(m[1]);
}

TEST(NavtoolAllan, PrintsTheImuKeysAndPlotsAStaticRecording) {
  TempDir dir;
  const CommandResult sim =
      navtool("sim --scenario mems-static --duration 900 --out " + dir.path());
  ASSERT_EQ(sim.status, 0) << sim.output;
  const std::string png = dir.file("allan.png");
  const CommandResult r = navtool("allan " + dir.file("imu.csv") + " --plot " + png);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("gyro_x"));
  EXPECT_THAT(r.output, HasSubstr("accel_z"));
  EXPECT_THAT(r.output, HasSubstr("[imu]"));
  // The scenario's datasheet values: 0.3 deg/sqrt(h), 0.06 m/s/sqrt(h), 200 Hz.
  EXPECT_NEAR(key_value(r.output, "gyro_arw_deg_per_sqrt_h"), 0.3, 0.03);
  EXPECT_NEAR(key_value(r.output, "accel_vrw_mps_per_sqrt_h"), 0.06, 0.006);
  EXPECT_NEAR(key_value(r.output, "rate_hz"), 200.0, 1e-6);
  EXPECT_THAT(r.output, HasSubstr("bias_process = \"gauss_markov\""));
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
}

TEST(NavtoolAllan, TheWindowLevelOfTheEngineRunningGoesIntoTheKeys) {
  TempDir dir;
  // car-mems at rest for its first minute, the engine running: about
  // 8 deg/sqrt(h) and 0.6 m/s/sqrt(h) of vibration on top of the datasheet's.
  const CommandResult sim = navtool("sim --scenario car-mems --duration 59 --out " + dir.path());
  ASSERT_EQ(sim.status, 0) << sim.output;
  const CommandResult r = navtool("allan " + dir.file("imu.csv") + " --window-s 50 --window-start 2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("white noise from the static window"));
  EXPECT_NEAR(key_value(r.output, "gyro_arw_deg_per_sqrt_h"), 8.0, 0.8);
  EXPECT_NEAR(key_value(r.output, "accel_vrw_mps_per_sqrt_h"), 0.6, 0.06);
}

TEST(NavtoolAllan, NamesAMissingFile) {
  const CommandResult r = navtool("allan /nonexistent/imu.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("/nonexistent/imu.csv"));
}

}  // namespace
}  // namespace navd::test

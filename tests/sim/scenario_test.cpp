// Scenario files: the built-ins load, a user motion file takes the van's
// sensor defaults, and bad files are rejected with the file, line and key.
#include "core/units.h"
#include "tools/sim/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

namespace navd::sim {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "user.toml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, BuiltinsLoad) {
  for (const std::string& name : builtin_scenario_names()) {
    const Scenario s = load_scenario(name);
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.motion.segments.empty()) << name;
    EXPECT_NEAR(s.motion.origin.lat_rad, 52.0 * kDegToRad, 1e-12) << name;
  }
  EXPECT_EQ(builtin_scenario_names().size(), 6u);
}

TEST(Scenario, ThermalDrivesTheVanMotionWhileWarmingUp) {
  const Scenario van = load_scenario("van"), th = load_scenario("thermal");
  ASSERT_EQ(th.motion.segments.size(), van.motion.segments.size());
  EXPECT_DOUBLE_EQ(th.motion.initial_yaw_rad, van.motion.initial_yaw_rad);
  EXPECT_DOUBLE_EQ(th.temperature.warmup_C, 30.0);
  EXPECT_FALSE(th.temperature.accel_coeff.isZero());
  EXPECT_TRUE(van.temperature.accel_coeff.isZero());
}

TEST(Scenario, UserMotionFileTakesDefaultsAndKeepsTargets) {
  const Scenario s = parse_scenario(R"(
[site]
lat_deg = -33.9
lon_deg = 18.4
h_m = 10.0
[[segment]]
duration_s = 10
speed_mps = 5
[[segment]]
duration_s = 12
ramp_s = 3
yaw_change_deg = 90
roll_deg = 2
[[segment]]
duration_s = 4
)",
                                    "user.toml");
  ASSERT_EQ(s.motion.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(s.motion.segments[0].ramp_s, 2.0);
  EXPECT_DOUBLE_EQ(s.motion.segments[1].speed_mps, 5.0);  // unchanged target
  EXPECT_DOUBLE_EQ(s.motion.segments[1].ramp_s, 3.0);
  EXPECT_NEAR(s.motion.segments[1].yaw_change_rad, 90.0 * kDegToRad, 1e-15);
  EXPECT_DOUBLE_EQ(s.motion.segments[2].yaw_change_rad, 0.0);  // a change, not a target
  EXPECT_NEAR(s.motion.segments[2].roll_rad, 2.0 * kDegToRad, 1e-15);
  EXPECT_NEAR(s.motion.origin.lat_rad, -33.9 * kDegToRad, 1e-15);
  EXPECT_DOUBLE_EQ(s.imu.rate_hz, 200.0);
  EXPECT_DOUBLE_EQ(s.gps.latency_s, 0.05);
  EXPECT_EQ(s.name, "user.toml");
}

TEST(Scenario, LoadsAFile) {
  const std::string path = std::string(NAVD_BINARY_DIR) + "/sim_scenario_test.toml";
  std::ofstream(path) << "name = \"mine\"\nperfect = true\n[[segment]]\nduration_s = 3\n";
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.name, "mine");
  EXPECT_TRUE(s.perfect);
}

TEST(Scenario, BadInputNamesFileLineAndKey) {
  EXPECT_EQ(error_of("[[segment]]\nduration_s = 5\nspeed = 3\n"),
            "user.toml:3: segment[1].speed: unknown key");
  EXPECT_EQ(error_of("[imu]\nrate_hz = \"fast\"\n[[segment]]\nduration_s = 5\n"),
            "user.toml:2: imu.rate_hz: expected a number");
  EXPECT_EQ(error_of("[gps]\nsigma_vertical_m = -1\n[[segment]]\nduration_s = 5\n"),
            "user.toml:2: gps.sigma_vertical_m: must not be negative");
  EXPECT_NE(error_of("[[segment]]\nduration_s = 5\nramp_s = 3\n").find("segment[1].ramp_s"),
            std::string::npos);
  EXPECT_NE(
      error_of("[[segment]]\nspeed_mps = 3\n").find("segment[1].duration_s: must be positive"),
      std::string::npos);
  EXPECT_NE(error_of("name = \"x\"\n").find("has no motion"), std::string::npos);
  EXPECT_NE(error_of("motion = \"van\"\n[[segment]]\nduration_s = 5\n").find("not both"),
            std::string::npos);
  EXPECT_NE(error_of("motion = \"nowhere\"\n").find("user.toml:1: motion:"), std::string::npos);
  EXPECT_NE(error_of("[mag]\nsoft_iron = [[1,0,0],[0,1,0]]\n[[segment]]\nduration_s = 5\n")
                .find("mag.soft_iron: expected three rows"),
            std::string::npos);
  EXPECT_NE(error_of("[[segment]]\nduration_s = 5 5\n").find("user.toml:2:"), std::string::npos);
  EXPECT_EQ(error_of("[gps]\noutages_s = [[5, 2]]\n[[segment]]\nduration_s = 5\n"),
            "user.toml:2: gps.outages_s: each pair needs 0 <= start < end");
  EXPECT_EQ(error_of("[gps]\noutages_s = [5, 2]\n[[segment]]\nduration_s = 5\n"),
            "user.toml:2: gps.outages_s: expected an array of [start, end] pairs");
  EXPECT_THROW(load_scenario("/nonexistent/scenario.toml"), std::runtime_error);
}

}  // namespace
}  // namespace navd::sim

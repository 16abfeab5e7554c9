// One validation: every configuration the Navigator rejects, `navtool config
// --check` rejects too, naming the file, the line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "config/config_loader.h"
#include "filter/config_check.h"
#include "filter/navigator.h"
#include "tests/support/process.h"

namespace navd {
namespace {

using testing::HasSubstr;
using testing::StartsWith;

struct Rejection {
  const char* key;
  std::function<void(FilterConfig&)> make_bad;  // the config as the Navigator is given it
  const char* toml;                             // the same in a config file
  int line;                                     // where --check must point
};

const Rejection kRejections[] = {
    {"imu.rate_hz", [](FilterConfig& c) { c.imu.rate_hz = 0.0; }, "[imu]\nrate_hz = 0\n", 2},
    {"imu.gyro_arw_deg_per_sqrt_h", [](FilterConfig& c) { c.imu.gyro_arw_rad_per_sqrts = 0.0; },
     "[imu]\ngyro_arw_deg_per_sqrt_h = 0.0\n", 2},
    {"imu.accel_vrw_mps_per_sqrt_h", [](FilterConfig& c) { c.imu.accel_vrw_mps_per_sqrts = 0.0; },
     "[imu]\n\naccel_vrw_mps_per_sqrt_h = 0\n", 3},
    {"imu.bias_tau_s", [](FilterConfig& c) { c.imu.bias_tau_s = 0.0; }, "[imu]\nbias_tau_s = 0.0\n", 2},
    {"imu.temp_sensor_sigma_C", [](FilterConfig& c) { c.imu.temp_sensor_sigma_C = 0.0; },
     "[imu]\ntemp_sensor_sigma_C = 0.0\n", 2},
    {"imu.max_gap_s", [](FilterConfig& c) { c.imu.max_gap_s = 0.0; }, "[imu]\nmax_gap_s = 0.0\n", 2},
    // The file cannot give more than three coefficients per axis.
    {"imu.thermal.accel_coeff_mps2", [](FilterConfig& c) { c.imu.thermal.order = 4; },
     "[imu.thermal]\naccel_coeff_mps2 = [[1, 2, 3, 4], [1, 2, 3, 4], [1, 2, 3, 4]]\n", 2},
    {"states.accel_temp", [](FilterConfig& c) { c.states.accel_temp = true; },
     "[states]\n\naccel_temp = true\n", 3},
    {"gps.gate_probability", [](FilterConfig& c) { c.gps.gate_probability = 1.0; },
     "[gps]\ngate_probability = 1.0\n", 2},
    {"gps.huber_probability", [](FilterConfig& c) { c.gps.huber_probability = 1.0; },
     "[gps]\nhuber_probability = 1.0\n", 2},
    {"gps.sigma_scale_max", [](FilterConfig& c) { c.gps.sigma_scale_max = 0.5; },
     "[gps]\nsigma_scale_max = 0.5\n", 2},
    {"gps.sigma_scale_max_rtk", [](FilterConfig& c) { c.gps.sigma_scale_max_rtk = 0.9; },
     "[gps]\nsigma_scale_max_rtk = 0.9\n", 2},
    {"gps.noise_scale_max", [](FilterConfig& c) { c.gps.noise_scale_max = 0.5; },
     "[gps]\n\nnoise_scale_max = 0.5\n", 3},
    {"gps.consistency_window", [](FilterConfig& c) { c.gps.consistency_window = -1; },
     "[gps]\nconsistency_window = -1\n", 2},
    {"gps.inflate_after_rejections", [](FilterConfig& c) { c.gps.inflate_after_rejections = -1; },
     "[gps]\ninflate_after_rejections = -1\n", 2},
    {"mag.sigma_nT", [](FilterConfig& c) { c.mag.sigma_nT = 0.0; }, "[mag]\nsigma_nT = 0.0\n", 2},
    {"mag.heading_sigma_deg", [](FilterConfig& c) { c.mag.heading_sigma_rad = 0.0; },
     "[mag]\nheading_sigma_deg = 0.0\n", 2},
    // Invertible to the loader's 1e-9 but not to the filter's 1e-6.
    {"mag.soft_iron", [](FilterConfig& c) { c.mag.soft_iron = Eigen::Vector3d(1e-2, 1e-2, 1e-3).asDiagonal(); },
     "[mag]\nsoft_iron = [[1e-2, 0, 0], [0, 1e-2, 0], [0, 0, 1e-3]]\n", 2},
    {"mag.gate_probability", [](FilterConfig& c) { c.mag.gate_probability = 0.0; },
     "[mag]\ngate_probability = 0.0\n", 2},
    {"mag.fuse_rate_hz", [](FilterConfig& c) { c.mag.fuse_rate_hz = 0.0; }, "[mag]\nfuse_rate_hz = 0\n", 2},
    {"constraints.zupt_sigma_mps", [](FilterConfig& c) { c.constraints.zupt_sigma_mps = 0.0; },
     "[constraints]\nzupt_sigma_mps = 0.0\n", 2},
    {"constraints.zaru_sigma_deg_per_h", [](FilterConfig& c) { c.constraints.zaru_sigma_radps = 0.0; },
     "[constraints]\nzaru_sigma_deg_per_h = 0.0\n", 2},
    {"constraints.nhc_sigma_mps", [](FilterConfig& c) { c.constraints.nhc_sigma_mps = 0.0; },
     "[constraints]\nnhc_sigma_mps = 0.0\n", 2},
    {"constraints.nhc_rate_hz", [](FilterConfig& c) { c.constraints.nhc_rate_hz = 0.0; },
     "[constraints]\nnhc_rate_hz = 0.0\n", 2},
    {"constraints.nhc_gate_probability", [](FilterConfig& c) { c.constraints.nhc_gate_probability = 1.0; },
     "[constraints]\nnhc_gate_probability = 1.0\n", 2},
    {"constraints.zupt_gate_probability", [](FilterConfig& c) { c.constraints.zupt_gate_probability = 0.0; },
     "[constraints]\nzupt_gate_probability = 0.0\n", 2},
    {"constraints.static_window_s", [](FilterConfig& c) { c.constraints.static_window_s = 0.004; },
     "[constraints]\nstatic_window_s = 0.004\n", 2},
    // A default made invalid by another key: put at the section's line.
    {"constraints.static_window_s", [](FilterConfig& c) { c.imu.rate_hz = 2.0; },
     "[imu]\nrate_hz = 2.0\n[constraints]\nzupt = true\n", 3},
    {"alignment.roll_pitch_sigma_deg", [](FilterConfig& c) { c.align.roll_pitch_sigma_rad = 0.0; },
     "[alignment]\nroll_pitch_sigma_deg = 0.0\n", 2},
    {"alignment.heading_sigma_deg", [](FilterConfig& c) { c.align.heading_sigma_rad = 0.0; },
     "[alignment]\nheading_sigma_deg = 0.0\n", 2},
    {"alignment.position_sigma_m", [](FilterConfig& c) { c.align.position_sigma_m = 0.0; },
     "[alignment]\nposition_sigma_m = 0.0\n", 2},
    {"alignment.velocity_sigma_mps", [](FilterConfig& c) { c.align.velocity_sigma_mps = 0.0; },
     "[alignment]\nvelocity_sigma_mps = 0.0\n", 2},
    {"filter.max_iterations", [](FilterConfig& c) { c.filter.max_iterations = 0; },
     "[filter]\nmax_iterations = 0\n", 2},
    {"filter.convergence_tol", [](FilterConfig& c) { c.filter.convergence_tol = -1.0; },
     "[filter]\nconvergence_tol = -1.0\n", 2},
    {"filter.delay_horizon_s", [](FilterConfig& c) { c.filter.delay_horizon_s = 6.0; },
     "[filter]\ndelay_horizon_s = 6.0\n", 2},
    {"output.rate_hz", [](FilterConfig& c) { c.filter.output_rate_hz = 0.0; }, "[output]\nrate_hz = 0\n", 2},
};

class NavigatorRejection : public testing::TestWithParam<Rejection> {};

TEST_P(NavigatorRejection, TheNavigatorThrowsNamingTheKey) {
  FilterConfig c;
  c.mag.mode = MagMode::Off;  // no reference field needed
  GetParam().make_bad(c);
  try {
    Navigator nav(c, nullptr);
    FAIL() << "the Navigator accepted a config with a bad " << GetParam().key;
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), StartsWith(std::string(GetParam().key) + ": "));
  }
}

TEST_P(NavigatorRejection, ConfigCheckRejectsItWithFileLineAndKey) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / (std::string("navd_validation_") + std::to_string(getpid()) + ".toml");
  std::ofstream(file) << GetParam().toml;
  const int line = GetParam().line;
  const test::CommandResult r = test::navtool("config --check " + file.string());
  std::filesystem::remove(file);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr(file.string() + ":" + std::to_string(line) + ": " + GetParam().key + ": "));
}

INSTANTIATE_TEST_SUITE_P(EveryRule, NavigatorRejection, testing::ValuesIn(kRejections));

TEST(NavigatorRejection, EveryRuleOfTheFilterHasACase) {
  std::set<std::string> covered;
  for (const Rejection& r : kRejections) covered.insert(r.key);
  for (const std::string& key : validated_keys()) EXPECT_EQ(covered.count(key), 1u) << key << " has no case";
}

TEST(NavigatorRejection, TheDefaultsAndTheReferenceFileAreValid) {
  EXPECT_TRUE(validate(FilterConfig{}).empty());
  EXPECT_TRUE(validate(load_config(std::string(NAVD_SOURCE_DIR) + "/config/navd.toml").filter).empty());
}

}  // namespace
}  // namespace navd

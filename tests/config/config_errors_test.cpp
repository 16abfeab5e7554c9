// Every class of bad input is an error naming the file, the line and the key.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "config/config_loader.h"

namespace navd {
namespace {

using testing::HasSubstr;

struct BadConfig {
  const char* name;
  const char* text;
  int line;
  const char* key;
  const char* why;  // part of the message the user acts on
};

const BadConfig kBadConfigs[] = {
    {"typo_in_key", "[imu]\nrate_hz = 100\ngyro_arw_deg_per_sqrth = 0.1\n", 3,
     "imu.gyro_arw_deg_per_sqrth", "unknown key; did you mean 'imu.gyro_arw_deg_per_sqrt_h'?"},
    {"key_in_wrong_section", "[imu]\nsigma_nT = 100\n", 2, "imu.sigma_nT",
     "did you mean 'mag.sigma_nT'?"},
    {"unknown_key_no_suggestion", "[gps]\n\n\nfrobnicate = 1\n", 4, "gps.frobnicate",
     "unknown key"},
    {"unknown_section", "[states]\n[imuu]\nrate_hz = 100\n", 2, "imuu",
     "unknown section; did you mean 'imu'?"},
    {"unknown_subsection", "[mag.refernce]\nmodel = \"x\"\n", 1, "mag.refernce",
     "did you mean 'mag.reference'?"},
    {"section_as_value", "imu = 3\n", 1, "imu", "must be a table"},
    {"string_for_number", "[imu]\n\nrate_hz = \"fast\"\n", 3, "imu.rate_hz",
     "expected a number, got string"},
    {"string_for_bool", "[states]\nlever_arm = \"yes\"\n", 2, "states.lever_arm",
     "expected true or false"},
    {"number_for_string", "[mag.reference]\nmodel = 2025\n", 2, "mag.reference.model",
     "expected a string"},
    {"float_for_integer", "[filter]\nmax_iterations = 2.5\n", 2, "filter.max_iterations",
     "expected an integer"},
    {"zero_iterations", "[filter]\nmax_iterations = 0\n", 2, "filter.max_iterations",
     "must be between 1"},
    {"two_element_vector", "[gps]\nlever_arm_b_m = [1.0, 2.0]\n", 2, "gps.lever_arm_b_m",
     "expected an array of 3 numbers, got an array of 2"},
    {"string_in_vector", "[output]\npoint_b_m = [1, \"2\", 3]\n", 2, "output.point_b_m",
     "expected a number"},
    {"rotation_not_vector", "[imu]\nbody_to_vehicle_rpy_deg = 90\n", 2,
     "imu.body_to_vehicle_rpy_deg", "expected an array of 3 numbers"},
    {"matrix_with_two_rows", "[mag]\nsoft_iron = [[1, 0, 0], [0, 1, 0]]\n", 2, "mag.soft_iron",
     "expected three rows"},
    {"matrix_with_short_row", "[mag]\nsoft_iron = [[1, 0, 0], [0, 1], [0, 0, 1]]\n", 2,
     "mag.soft_iron", "expected an array of 3 numbers, got an array of 2"},
    {"singular_matrix", "[mag]\nsoft_iron = [[1, 0, 0], [0, 0, 0], [0, 0, 1]]\n", 2,
     "mag.soft_iron", "invertible"},
    {"ragged_thermal_rows", "[imu.thermal]\naccel_coeff_mps2 = [[1e-4, 0], [1e-4], [1e-4]]\n", 2,
     "imu.thermal.accel_coeff_mps2", "same length"},
    {"negative_sigma", "[gps]\nlever_arm_sigma_m = -0.1\n", 2, "gps.lever_arm_sigma_m",
     "must be >= 0, got -0.1"},
    {"zero_rate", "[mag]\nfuse_rate_hz = 0\n", 2, "mag.fuse_rate_hz", "must be > 0, got 0"},
    {"probability_one", "[gps]\ngate_probability = 1\n", 2, "gps.gate_probability",
     "between 0 and 1"},
    {"not_finite", "[imu]\nbias_tau_s = inf\n", 2, "imu.bias_tau_s", "must be finite"},
    {"unknown_enum", "[mag]\nmode = \"vectr\"\n", 2, "mag.mode",
     "\"vectr\" is not one of \"vector\", \"heading\", \"off\""},
    {"unknown_align_mode", "[alignment]\nmode = \"moving\"\n", 2, "alignment.mode",
     "\"static\", \"in_motion\", \"auto\""},
    {"syntax_error", "[imu]\nrate_hz = 100\naccel_vrw_mps_per_sqrt_h = 0.05.1\n", 3,
     "imu.accel_vrw_mps_per_sqrt_h", "TOML syntax error"},
    {"channel_out_of_range", "[imu.device]\ngyro_channel = [0, 1, 16]\n", 2,
     "imu.device.gyro_channel", "must be between 0 and 15, got 16"},
    {"scan_order_too_short", "[imu.device]\nscan_order = [0, 1]\n", 2, "imu.device.scan_order",
     "expected an array of 16 integers, got 2"},
    {"channel_used_twice", "[states]\n[imu.device]\naccel_channel = [2, 4, 5]\n", 2, "imu.device",
     "accel_channel[x]: channel 2 is already used by gyro_channel[z]"},
    {"link_cannot_carry_frames", "[mag.device]\nframes = \"serial\"\nlink = \"can\"\n", 3,
     "mag.device.link", "\"can\" cannot reach this device"},
    {"gps_on_modbus", "[gps.device]\nlink = \"modbus_tcp\"\n", 2, "gps.device.link",
     "use none or serial"},
    {"pps_on_gps_stream", "[gps.device.pps]\nstream = 1\n", 1, "gps.device", "pps_stream"},
    {"unterminated_header", "[gps]\nmin_sigma_m = 1\n[mag\n", 3, "mag", "TOML syntax error"},
    {"udp_destination_without_port", "[output.udp.nav]\n\ndestinations = [\"127.0.0.1\"]\n", 3,
     "output.udp.nav.destinations", "\"127.0.0.1\" is not ADDRESS:PORT"},
    {"udp_destination_host_name", "[output.udp.nmea]\ndestinations = [\"localhost:10110\"]\n", 2,
     "output.udp.nmea.destinations", "\"localhost\" is not an IPv4 address"},
    {"udp_destination_port_range",
     "[output.udp.status]\nrate_hz = 2\ndestinations = [\"127.0.0.1:1\", \"10.0.0.1:70000\"]\n", 3,
     "output.udp.status.destinations", "port \"70000\" is not between 1 and 65535"},
    {"udp_destinations_not_a_list", "[output.udp.nav]\ndestinations = \"127.0.0.1:10111\"\n", 2,
     "output.udp.nav.destinations", "expected an array of strings, got string"},
    {"udp_destination_not_a_string", "[output.udp.nav]\ndestinations = [10111]\n", 2,
     "output.udp.nav.destinations", "expected a string, got integer"},
    {"udp_zero_rate", "[output.udp.nmea]\nrate_hz = 0\n", 2, "output.udp.nmea.rate_hz",
     "must be > 0"},
    {"udp_ttl_range", "[output.udp]\nmulticast_ttl = 256\n", 2, "output.udp.multicast_ttl",
     "must be between 0 and 255, got 256"},
    {"udp_talker", "[output.udp]\n\nnmea_talker = \"gps\"\n", 3, "output.udp.nmea_talker",
     "\"gps\" is not two upper-case letters"},
    {"udp_multicast_interface", "[output.udp]\nmulticast_interface = \"eth0\"\n", 2,
     "output.udp.multicast_interface", "\"eth0\" is not an IPv4 address"},
    {"udp_typo", "[output.udp.nav]\nrate_hs = 5\n", 2, "output.udp.nav.rate_hs",
     "did you mean 'output.udp.nav.rate_hz'?"},
};

class BadConfigTest : public testing::TestWithParam<BadConfig> {};

TEST_P(BadConfigTest, ErrorNamesFileLineAndKey) {
  const BadConfig& bad = GetParam();
  try {
    parse_config(bad.text, "bad.toml");
    FAIL() << "accepted:\n" << bad.text;
  } catch (const ConfigError& e) {
    const std::string where = "bad.toml:" + std::to_string(bad.line) + ": ";
    EXPECT_THAT(e.what(), testing::StartsWith(where + bad.key + ": "));
    EXPECT_THAT(e.what(), HasSubstr(bad.why));
    EXPECT_EQ(e.file(), "bad.toml");
    EXPECT_EQ(e.line(), bad.line);
    EXPECT_EQ(e.key(), bad.key);
  }
}

INSTANTIATE_TEST_SUITE_P(ConfigErrors, BadConfigTest, testing::ValuesIn(kBadConfigs),
                         [](const testing::TestParamInfo<BadConfig>& p) {
                           return std::string(p.param.name);
                         });

TEST(ConfigErrors, IntegersAreAcceptedWhereFloatsAreExpected) {
  const NavdConfig c = parse_config("[imu]\nrate_hz = 100\nbias_tau_s = 7200\n", "int.toml");
  EXPECT_EQ(c.filter.imu.rate_hz, 100.0);
  EXPECT_EQ(c.filter.imu.bias_tau_s, 7200.0);
}

TEST(ConfigErrors, MissingFileIsNamed) {
  try {
    load_config("/nonexistent/navd.toml");
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/navd.toml"));
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
    EXPECT_EQ(e.line(), 0);
  }
}

TEST(ConfigErrors, LoadConfigReportsThePathItRead) {
  const std::string path = NAVD_BINARY_DIR "/tests/config/bad_key.toml";
  {
    std::ofstream out(path);
    out << "[alignment]\nmode = \"auto\"\nheading_sigma = 2\n";
  }
  try {
    load_config(path);
    FAIL() << "expected an error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), testing::StartsWith(
                              path + ":3: alignment.heading_sigma: unknown key; "
                                     "did you mean 'alignment.heading_sigma_deg'?"));
  }
}

}  // namespace
}  // namespace navd

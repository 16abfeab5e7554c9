#include "config/config_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "core/units.h"
#include "filter/rotation.h"
#include "config_compare.h"

namespace navd {
namespace {

using testing::ElementsAreArray;
using testing::IsEmpty;

const std::string kReference = NAVD_SOURCE_DIR "/config/navd.toml";

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Full dotted keys in file order: from the tables of docs/config.md, or from
// the key lines of a TOML file (commented-out keys included).
std::vector<std::string> doc_keys() {
  std::vector<std::string> keys;
  std::istringstream in(read_file(NAVD_SOURCE_DIR "/docs/config.md"));
  std::string line, section;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, std::regex(R"(## \[(.+)\])"))) section = m[1];
    else if (std::regex_match(line, m, std::regex(R"(\| (\w+) \|.*)")) && m[1] != "key")
      keys.push_back(section + "." + m[1].str());
  }
  return keys;
}

std::vector<std::string> toml_keys(const std::string& text, bool with_commented) {
  std::vector<std::string> keys;
  std::istringstream in(text);
  std::string line, section;
  std::smatch m;
  const std::regex key(with_commented ? R"((?:# )?(\w+) = .*)" : R"((\w+) = .*)");
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, std::regex(R"(\[(.+)\])"))) section = m[1];
    else if (std::regex_match(line, m, key)) keys.push_back(section + "." + m[1].str());
  }
  return keys;
}

// Every member different from its default, in SI, as a program (navtool sim)
// would fill it.
// Every link member changed; `kind` and the tty path make it a valid link.
void set_non_default(LinkConfig& l, LinkKind kind, const std::string& path) {
  l.kind = kind;
  l.path = path;
  l.line = {57600, 7, drv::Parity::Even, 2};
  l.flow = drv::FlowControl::RtsCts;
  l.host = "10.0.0.7";
  l.port = 1502;
  l.unit = 17;
  l.response_timeout_s = 0.25;
  l.poll_rate_hz = 80.0;
  l.interface = "can1";
}

void set_non_default(EdgeLineConfig& e, int line) {
  e.enabled = true;
  e.chip = "gpiochip2";
  e.line = line;
}

void set_non_default(DevicesConfig& d) {
  set_non_default(d.imu_link, LinkKind::ModbusTcp, "/dev/ttyIMU");
  set_non_default(d.gps_link, LinkKind::Serial, "/dev/ttyGPS");
  set_non_default(d.mag_link, LinkKind::Can, "/dev/ttyMAG");
  set_non_default(d.imu_data_ready, 17);
  set_non_default(d.gps_pps, 18);
  d.imu_calibration_file = "cal/imu-4711.toml";
  drv::AdcImuConfig& imu = d.imu;
  imu.card_stream = 10;
  imu.can_base_id = 0x200;
  imu.model = drv::CalibrationModel::Manufacturer;
  imu.strict_device_id = true;
  imu.scan_rate_hz = 100.0;
  imu.full_scale_V = 5.0;
  imu.channel_period_s = 25e-6;
  imu.scan_start_offset_s = 1e-5;
  imu.ring_size = 4;
  imu.read_latency_s = 0.004;
  imu.clock_leak_ppm = 50.0;
  imu.gyro_channel = {3, 4, 5};
  imu.accel_channel = {0, 1, 2};
  imu.accel_temp_channel = {12, 13, -1};
  imu.gyro_temp_channel = {-1, 14, 15};
  imu.scan_order = {15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0};
  imu.data_ready_stream = 13;
  drv::gps::GpsDecoderConfig& gps = d.gps;
  gps.gps_stream = 11;
  gps.protocol = drv::gps::GpsProtocol::Ubx;
  gps.leap_seconds = 19;
  gps.latency_s = 0.08;
  gps.clock_window = 64;
  gps.default_sigma_h_m = 2.5;
  gps.default_sigma_up_m = 5.5;
  gps.default_sigma_v_mps = 0.3;
  gps.min_fix = GpsFix::Differential;
  gps.hunt_bauds = {9600, 4800};
  gps.setup = true;
  gps.rate_hz = 5.0;
  gps.ubx_port = 2;
  gps.novatel_port = "COM2";
  gps.pps_stream = 14;
  gps.pps_rising = false;
  drv::MagDecoderConfig& mag = d.mag;
  mag.transport = drv::MagTransport::Can;
  mag.stream = 12;
  mag.latency_ns = 1'500'000;
  mag.range_nT = 65000.0;
  mag.modbus.first_register = 30;
  mag.modbus.channels = 4;
  mag.modbus.coding = drv::MagAdcCoding::OffsetBinary;
  mag.modbus.full_scale_V = 5.0;
  mag.modbus.scale_nT_per_V = {20000.0, 20000.5, 19999.5};
  mag.modbus.temperature_C_per_V = 50.0;
  mag.modbus.temperature_offset_C = -2.5;
  mag.modbus.offset_nT = {10.0, -20.0, 30.5};
  mag.can.base_id = 0x18ff0010;
  mag.can.extended = true;
}

NavdConfig non_default() {
  NavdConfig c;
  FilterConfig& f = c.filter;
  StateSelection& s = f.states;
  for (bool* b : {&s.accel_bias, &s.gyro_bias, &s.accel_scale, &s.accel_nonorth, &s.gyro_scale,
                  &s.gyro_misalign, &s.accel_temp, &s.mag_bias, &s.lever_arm, &s.gps_time_offset, &s.mount})
    *b = !*b;
  f.imu.rate_hz = 400.0;
  f.imu.max_gap_s = 0.25;
  f.constraints.nhc_gate_probability = 0.999;
  f.constraints.zupt_gate_probability = 0.99;
  f.imu.C_b_v = euler_to_C_b_n(0.01, -0.02, 3.0);
  f.imu.mount_sigma_rad = 0.07;
  f.gps.lever_arm_turn_rad = 2.0;
  f.imu.accel_vrw_mps_per_sqrts = 0.0123;
  f.imu.gyro_arw_rad_per_sqrts = 3.3e-5;
  f.imu.bias_process = BiasProcess::GaussMarkov;
  f.imu.bias_tau_s = 1234.5;
  f.imu.accel_bias_sigma_mps2 = 0.0021;
  f.imu.accel_bias_process = 0.0007;
  f.imu.gyro_bias_sigma_radps = 2.2e-5;
  f.imu.gyro_bias_process = 1.1e-5;
  f.imu.accel_scale_sigma = 2.5e-4;
  f.imu.accel_nonorth_sigma = 3.5e-4;
  f.imu.gyro_scale_sigma = 4.5e-4;
  f.imu.gyro_misalign_sigma = 5.5e-4;
  f.imu.param_process = 1.7e-8;
  f.imu.temp_initial_sigma_C = 2.5;
  f.imu.temp_process_C_per_sqrts = 0.07;
  f.imu.temp_sensor_sigma_C = 0.3;
  f.imu.thermal.T_ref_C = 25.5;
  f.imu.thermal.order = 2;
  f.imu.thermal.c << 1e-4, -2e-6, 0.0, 3e-4, 4e-6, 0.0, -5e-4, 6e-6, 0.0;
  f.gps.lever_arm_b_m = {1.25, -0.5, -1.75};
  f.gps.lever_arm_sigma_m = 0.2;
  f.gps.time_offset_sigma_s = 0.03;
  f.gps.fuse_velocity = false;
  f.gps.gate_probability = 0.999;
  f.gps.huber_probability = 0.99;
  f.gps.reset_after_rejected_s = 7.5;
  f.gps.min_sigma_m = 0.02;
  f.mag.mode = MagMode::Heading;
  f.mag.C_m_b = euler_to_C_b_n(-3.0, 1.2, -0.4);
  f.mag.soft_iron << 1.01, 0.02, -0.03, 0.02, 0.98, 0.01, -0.03, 0.01, 1.02;
  f.mag.hard_iron_nT = {120.0, -340.5, 55.25};
  f.mag.sigma_nT = 150.0;
  f.mag.heading_sigma_rad = 0.03;
  f.mag.bias_sigma_nT = 300.0;
  f.mag.bias_process_nT_per_sqrts = 0.5;
  f.mag.magnitude_gate_nT = 1500.0;
  f.mag.dip_gate_rad = 0.07;
  f.mag.gate_probability = 0.99;
  f.mag.fuse_rate_hz = 5.0;
  f.constraints.zupt = false;
  f.constraints.zaru = false;
  f.constraints.nhc = false;
  f.constraints.zupt_sigma_mps = 0.02;
  f.constraints.zaru_sigma_radps = 2e-4;
  f.constraints.nhc_sigma_mps = 0.1;
  f.constraints.nhc_rate_hz = 20.0;
  f.constraints.nhc_min_speed_mps = 2.0;
  f.constraints.static_window_s = 1.5;
  f.constraints.static_accel_std_mps2 = 0.03;
  f.constraints.static_gyro_std_radps = 0.004;
  f.constraints.static_gps_speed_mps = 0.1;
  f.constraints.static_rate_radps = 0.02 * kDegToRad;
  f.constraints.static_max_speed_mps = 0.25;
  f.align.mode = AlignMode::InMotion;
  f.align.static_duration_s = 20.0;
  f.align.min_speed_mps = 5.0;
  f.align.roll_pitch_sigma_rad = 0.02;
  f.align.heading_sigma_rad = 0.05;
  f.align.position_sigma_m = 3.0;
  f.align.velocity_sigma_mps = 0.3;
  f.align.has_initial_position = true;
  f.align.initial_position_deg_deg_m = {52.5, 4.25, 12.0};
  f.filter.max_iterations = 5;
  f.filter.convergence_tol = 1e-7;
  f.filter.delay_horizon_s = 0.35;
  f.filter.output_rate_hz = 50.0;
  f.filter.output_point_b_m = {0.5, 0.0, -0.25};
  f.mag_model_name = "igrf13";
  f.mag_model_dir = "/opt/models/mag \"x\"";
  f.mag_fixed_field = true;
  f.mag_fixed_field_n_nT = {19500.0, 300.25, 44800.0};
  f.decimal_year = 2027.125;
  c.output.covariance = true;
  c.output.nis_log = "nis.csv";
  UdpOutputConfig& u = c.output.udp;
  u.nav = {{"10.1.2.3:9000", "239.1.2.3:9001"}, 25.0};
  u.status = {{}, 0.5};
  u.nmea = {{"192.168.1.255:10110"}, 2.0};
  u.multicast_ttl = 4;
  u.multicast_loop = false;
  u.multicast_interface = "10.1.2.1";
  u.device = "van-7";
  u.nmea_talker = "IN";
  set_non_default(c.devices);
  DaemonConfig& d = c.daemon;
  d.threads.mlockall = true;
  d.threads.filter = {40, {1}};
  d.threads.imu = {45, {0, 1}};
  d.threads.gps = {30, {2}};
  d.threads.mag = {35, {3}};
  d.threads.recorder = {1, {0}};
  d.recording = {true, "/data/rec", 2.5, 1 << 20, 600.0, 1 << 24, 1 << 16};
  d.state = {"/srv/navd/state", 30.0, 9.0};
  d.log_level = LogLevel::Debug;
  return c;
}

TEST(ConfigLoader, ReferenceConfigGivesExactlyTheDefaults) {
  const NavdConfig c = load_config(kReference);
  EXPECT_THAT(test::ConfigDiff(c, NavdConfig{}).differences(), IsEmpty());
  EXPECT_EQ(c.source, kReference);
}

TEST(ConfigLoader, ReferenceConfigListsEveryDocumentedKeyInOrder) {
  const std::vector<std::string> documented = doc_keys();
  ASSERT_GE(documented.size(), 80u);
  EXPECT_THAT(toml_keys(read_file(kReference), true), ElementsAreArray(documented));
  // Every key but the three optional ones is set in the reference config.
  EXPECT_EQ(toml_keys(read_file(kReference), false).size(), documented.size() - 3);
}

TEST(ConfigLoader, WriterCoversEveryMemberAndEveryDocumentedKey) {
  const NavdConfig c = non_default();
  const test::ConfigDiff vs_default(c, NavdConfig{});
  EXPECT_EQ(static_cast<int>(vs_default.differences().size()), vs_default.fields())
      << "non_default() must change every member";
  EXPECT_THAT(toml_keys(to_toml(c), false), ElementsAreArray(doc_keys()));
}

TEST(ConfigLoader, ToTomlRoundTripsANonDefaultConfig) {
  // Values set in SI come back within one ulp: some doubles are not the
  // conversion of any file value (deg/h, mg, ... to SI rounds).
  const NavdConfig c = non_default();
  const NavdConfig once = parse_config(to_toml(c), "once.toml");
  EXPECT_THAT(test::ConfigDiff(once, c, 1e-15, 2.3e-16).differences(), IsEmpty());
  // Values read from a file come back exactly.
  const NavdConfig twice = parse_config(to_toml(once), "twice.toml");
  EXPECT_THAT(test::ConfigDiff(twice, once, 1e-15).differences(), IsEmpty());
  EXPECT_EQ(twice.source, "twice.toml");
  // The random-walk form of the bias process values, and no optional keys.
  NavdConfig rw = once;
  rw.filter.imu.bias_process = BiasProcess::RandomWalk;
  rw.filter.imu.thermal = ThermalModel{};
  rw.filter.states.accel_temp = false;  // the temperature states need the thermal model
  rw.filter.mag_fixed_field = false;
  rw.filter.mag_fixed_field_n_nT.setZero();
  const NavdConfig rw_once = parse_config(to_toml(rw), "rw.toml");
  EXPECT_THAT(test::ConfigDiff(rw_once, rw, 1e-15, 2.3e-16).differences(), IsEmpty());
  EXPECT_THAT(test::ConfigDiff(parse_config(to_toml(rw_once), "rw2.toml"), rw_once, 1e-15)
                  .differences(),
              IsEmpty());
}

TEST(ConfigLoader, RoundTripIsExactForValuesWrittenInFileUnits) {
  const std::string text = R"(
[imu]
gyro_arw_deg_per_sqrt_h = 0.015
gyro_bias_sigma_deg_per_h = 0.007
gyro_bias_process_deg_per_h = 0.0371
accel_bias_sigma_mg = 0.05
accel_bias_process_mg = 0.0173
accel_nonorth_sigma_urad = 77.7
param_process_ppm_per_sqrt_h = 3.3
[mag]
dip_gate_deg = 2.7
[constraints]
zaru_sigma_deg_per_h = 17.3
)";
  const NavdConfig c = parse_config(text, "file.toml");
  EXPECT_THAT(test::ConfigDiff(parse_config(to_toml(c), "again.toml"), c).differences(), IsEmpty());
  // And is written back as the user wrote it, also where the inverse of the
  // unit's factors lands an ulp beside it (0.05 mg read back as
  // 0.05000000000000001, 0.007 deg/h as 0.007000000000000001).
  const std::string again = to_toml(c);
  for (const char* line : {"gyro_bias_process_deg_per_h = 0.0371  #", "zaru_sigma_deg_per_h = 17.3  #",
                           "accel_bias_sigma_mg = 0.05  #", "gyro_bias_sigma_deg_per_h = 0.007  #",
                           "gyro_arw_deg_per_sqrt_h = 0.015  #"})
    EXPECT_THAT(again, testing::HasSubstr(line));
}

TEST(ConfigLoader, ConvertsFileUnitsToSi) {
  const NavdConfig c = parse_config(R"(
[imu]
gyro_arw_deg_per_sqrt_h = 0.15
accel_vrw_mps_per_sqrt_h = 0.06
gyro_bias_sigma_deg_per_h = 3
gyro_bias_process_deg_per_h = 0.02
accel_bias_sigma_mg = 2
accel_bias_process_mg = 0.05
accel_scale_sigma_ppm = 300
gyro_misalign_sigma_urad = 50
param_process_ppm_per_sqrt_h = 6
body_to_vehicle_rpy_deg = [10, -20, 30]
[mag]
mag_to_body_rpy_deg = [0, 0, 90]
heading_sigma_deg = 4
dip_gate_deg = 5
[constraints]
zaru_sigma_deg_per_h = 36
static_gyro_std_deg_per_s = 0.5
[alignment]
roll_pitch_sigma_deg = 1
)", "units.toml");
  const ImuConfig& imu = c.filter.imu;
  const double deg_per_h = kDegToRad / 3600.0, g = kG0_mps2;
  EXPECT_DOUBLE_EQ(imu.gyro_arw_rad_per_sqrts, 0.15 * kDegToRad / 60.0);
  EXPECT_DOUBLE_EQ(imu.accel_vrw_mps_per_sqrts, 0.06 / 60.0);
  EXPECT_DOUBLE_EQ(imu.gyro_bias_sigma_radps, 3.0 * deg_per_h);
  EXPECT_DOUBLE_EQ(imu.gyro_bias_process, 0.02 * deg_per_h / 60.0);  // random walk per sqrt(h)
  EXPECT_DOUBLE_EQ(imu.accel_bias_sigma_mps2, 2e-3 * g);
  EXPECT_DOUBLE_EQ(imu.accel_bias_process, 0.05e-3 * g / 60.0);
  EXPECT_DOUBLE_EQ(imu.accel_scale_sigma, 3e-4);
  EXPECT_DOUBLE_EQ(imu.gyro_misalign_sigma, 5e-5);
  EXPECT_DOUBLE_EQ(imu.param_process, 6e-6 / 60.0);
  EXPECT_TRUE(imu.C_b_v.isApprox(euler_to_C_b_n(10 * kDegToRad, -20 * kDegToRad, 30 * kDegToRad), 1e-15));
  // 90 deg yaw: magnetometer x along body y.
  EXPECT_TRUE((c.filter.mag.C_m_b * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_DOUBLE_EQ(c.filter.mag.heading_sigma_rad, 4 * kDegToRad);
  EXPECT_DOUBLE_EQ(c.filter.mag.dip_gate_rad, 5 * kDegToRad);
  EXPECT_DOUBLE_EQ(c.filter.constraints.zaru_sigma_radps, 36 * deg_per_h);
  EXPECT_DOUBLE_EQ(c.filter.constraints.static_gyro_std_radps, 0.5 * kDegToRad);
  EXPECT_DOUBLE_EQ(c.filter.align.roll_pitch_sigma_rad, kDegToRad);
}

TEST(ConfigLoader, GaussMarkovProcessIsASteadyStateSigmaInTheBiasUnit) {
  const NavdConfig c = parse_config(R"(
[imu]
bias_process = "gauss_markov"
gyro_bias_process_deg_per_h = 0.02
accel_bias_process_mg = 0.05
)", "gm.toml");
  EXPECT_EQ(c.filter.imu.bias_process, BiasProcess::GaussMarkov);
  EXPECT_DOUBLE_EQ(c.filter.imu.gyro_bias_process, 0.02 * kDegToRad / 3600.0);
  EXPECT_DOUBLE_EQ(c.filter.imu.accel_bias_process, 0.05e-3 * kG0_mps2);
}

TEST(ConfigLoader, OptionalThermalModelAndFixedField) {
  const NavdConfig none = parse_config("", "empty.toml");
  EXPECT_EQ(none.filter.imu.thermal.order, 0);
  EXPECT_FALSE(none.filter.mag_fixed_field);
  const NavdConfig c = parse_config(R"(
[imu.thermal]
reference_C = 25
accel_coeff_mps2 = [[1e-4, 2e-6], [3e-4, 4e-6], [5e-4, 6e-6]]
[mag.reference]
fixed_field_ned_nT = [19500, 300, 44800]
)", "opt.toml");
  const ThermalModel& t = c.filter.imu.thermal;
  EXPECT_EQ(t.order, 2);
  EXPECT_EQ(t.T_ref_C, 25.0);
  EXPECT_EQ(t.c(2, 1), 6e-6);
  EXPECT_EQ(t.c(1, 0), 3e-4);
  EXPECT_EQ(t.c(0, 2), 0.0);
  EXPECT_TRUE(c.filter.mag_fixed_field);
  EXPECT_EQ(c.filter.mag_fixed_field_n_nT, Eigen::Vector3d(19500, 300, 44800));
}

TEST(ConfigLoader, OutputSectionFillsFilterOptionsAndOutputConfig) {
  const NavdConfig c = parse_config(R"(
[output]
rate_hz = 10
point_b_m = [1, 2, 3]
covariance = true
nis_log = "nis.csv"
[states]
lever_arm = true
)", "out.toml");
  EXPECT_EQ(c.filter.filter.output_rate_hz, 10.0);
  EXPECT_EQ(c.filter.filter.output_point_b_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_TRUE(c.output.covariance);
  EXPECT_EQ(c.output.nis_log, "nis.csv");
  EXPECT_TRUE(c.filter.states.lever_arm);
  EXPECT_EQ(c.source, "out.toml");
}

TEST(ConfigLoader, UdpOutputSectionsSetDestinationsRatesAndSocketOptions) {
  const NavdConfig c = parse_config(R"(
[output.udp]
multicast_ttl = 8
multicast_loop = false
multicast_interface = "127.0.0.1"
nmea_talker = "IN"
[output.udp.nav]
destinations = ["127.0.0.1:9000", "239.255.0.1:9001"]
rate_hz = 50
[output.udp.status]
destinations = []
[output.udp.nmea]
rate_hz = 5
)", "udp.toml");
  const UdpOutputConfig& u = c.output.udp;
  EXPECT_EQ(u.multicast_ttl, 8);
  EXPECT_FALSE(u.multicast_loop);
  EXPECT_EQ(u.multicast_interface, "127.0.0.1");
  EXPECT_EQ(u.nmea_talker, "IN");
  EXPECT_EQ(u.device, "navd");
  EXPECT_THAT(u.nav.destinations, ElementsAreArray({"127.0.0.1:9000", "239.255.0.1:9001"}));
  EXPECT_EQ(u.nav.rate_hz, 50.0);
  EXPECT_THAT(u.status.destinations, IsEmpty());
  EXPECT_EQ(u.status.rate_hz, 1.0);
  EXPECT_THAT(u.nmea.destinations, ElementsAreArray({"127.0.0.1:10110"}));
  EXPECT_EQ(u.nmea.rate_hz, 5.0);
  const UdpEndpoint e = parse_udp_endpoint(u.nav.destinations[1]);
  EXPECT_EQ(e.host, "239.255.0.1");
  EXPECT_EQ(e.port, 9001);
}

// imu.data did nothing: old files that carry it still load, new ones do not
// get it.
TEST(ConfigLoader, RetiredImuDataIsAcceptedAndNoLongerWritten) {
  EXPECT_NO_THROW(parse_config("[imu]\ndata = \"increment\"\n", "old.toml"));
  EXPECT_EQ(to_toml(NavdConfig{}).find("\ndata = "), std::string::npos);
}

}  // namespace
}  // namespace navd

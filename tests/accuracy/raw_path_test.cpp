// `navtool run --log`: the van drive recorded as raw.navlog by the simulator
// (ADC counts through the inverse calibration with multiplexer skew and charge
// injection; GPS bytes; fluxgate frames) and decoded by the drivers gives the
// CSV path's solution within what each format's resolution allows. The
// tolerances (RMS of the difference between the two solutions from 20 s on)
// are stated per receiver protocol in docs/accuracy.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/thermal_model.h"
#include "tests/accuracy/drive.h"
#include "runtime/log_inputs.h"
#include "tools/sim/raw_writer.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sim_writer.h"

namespace navd::test {
namespace {

constexpr double kDuration_s = 200.0;
constexpr double kFrom_s = 20.0;

struct Tolerance {
  const char* name;
  drv::gps::GpsProtocol gps;
  bool imu_can;
  drv::MagTransport mag;
  bool edges;  // data-ready and PPS lines recorded
  double pos_m, vel_mps, att_deg;
};

// NovAtel carries doubles but only ECEF sigmas, whose NED diagonal is not the
// receiver's; UBX rounds to 1e-7 deg (11 mm) and 1 mm/s; NMEA has 1e-7
// arc-minute (0.2 mm) but no vertical velocity and 0.001 knot speed. The
// IMU's 16-bit counts (1.2e-3 m/s^2, 5.3e-5 rad/s) and the skew
// interpolation are common to all.
const Tolerance kCases[] = {
    {"novatel_modbus_serial", drv::gps::GpsProtocol::Novatel, false, drv::MagTransport::Serial,
     true, 0.003, 0.0015, 0.003},
    {"ubx_can_can", drv::gps::GpsProtocol::Ubx, true, drv::MagTransport::Can, true, 0.002,
     0.001, 0.002},
    {"nmea_modbus_modbus_no_edges", drv::gps::GpsProtocol::Nmea, false,
     drv::MagTransport::Modbus, false, 0.005, 0.002, 0.004},
};

class RawPath : public testing::TestWithParam<Tolerance> {};

TEST_P(RawPath, SolutionMatchesTheCsvPath) {
  const Tolerance& c = GetParam();
  sim::Scenario sc = sim::load_scenario("van");
  sc.raw.gps_protocol = c.gps;
  sc.raw.imu_can = c.imu_can;
  sc.raw.mag_frames = c.mag;
  sc.raw.data_ready = sc.raw.pps = c.edges;
  const sim::Simulation sim = sim::simulate(sc, 1, kDuration_s);
  const std::string path = NAVD_BINARY_DIR "/tests/accuracy/raw_" + std::string(c.name) + ".navlog";
  sim::write_raw_navlog(sim, path);

  // The calibration comes from the recording's header.
  NavdConfig cfg = sim.config;
  cfg.devices.imu_calibration_file.clear();
  const runtime::LogInputs log = runtime::read_log_inputs(cfg, path);
  std::cout << log.summary;
  for (const std::string& w : log.warnings) ADD_FAILURE() << "warning: " << w;
  for (const char* fault : {"missed=", "restarts=", "bad_", "checksum", "duplicates="})
    EXPECT_EQ(log.summary.find(fault), std::string::npos) << fault;
  // Every sample comes through, but for the drive's last scan or two when
  // the card's last ring read came before them.
  EXPECT_GE(log.inputs.imu.size() + 2, sim.imu.size());
  EXPECT_LE(log.inputs.imu.size(), sim.imu.size());
  ASSERT_FALSE(log.inputs.imu.empty());
  EXPECT_EQ(log.inputs.imu.front().t_ns, sim.imu.front().t_ns) << "scan times: the simulation's";
  EXPECT_EQ(log.inputs.gps.size(), sim.gps.size());
  EXPECT_EQ(log.inputs.mag.size(), sim.mag.size());

  const Drive csv = run_drive(sim, sim.config, kFrom_s);
  const Drive raw = run_inputs(log.inputs, runtime::config_for_decoded(cfg, log.calibration),
                               sim::truth_table(sim.truth), kFrom_s);
  const post::EvalResult diff = post::evaluate(csv.solution, raw.solution, kFrom_s);
  std::cout << "raw path minus CSV path:\n" << post::format_table(diff);
  const auto& s = diff.stats;
  for (int i = 0; i < 3; ++i) EXPECT_LE(s[i].rms, c.pos_m) << post::error_component_names()[i];
  for (int i = 3; i < 6; ++i) EXPECT_LE(s[i].rms, c.vel_mps) << post::error_component_names()[i];
  for (int i = 6; i < 9; ++i) EXPECT_LE(s[i].rms, c.att_deg) << post::error_component_names()[i];
  EXPECT_GT(diff.epochs.size(), 35000u);
  EXPECT_EQ(raw.run.counters.numerical_faults, 0);
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Protocols, RawPath, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<Tolerance>& i) { return i.param.name; });

// The accelerometer thermal bias is in the counts (the sensor's); the decoder
// removes it when the filter has no temperature states and leaves it to the
// filter when it has: exactly once either way. Double or no compensation
// would shift the mean decoded force by the whole bias (over 3e-3 m/s^2
// here, 30 times the tolerance).
TEST(RawPath, ThermalBiasIsRemovedExactlyOnce) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("thermal"), 1, 300.0);
  const std::string path = NAVD_BINARY_DIR "/tests/accuracy/raw_thermal.navlog";
  sim::write_raw_navlog(sim, path);
  for (const bool states : {true, false}) {
    NavdConfig cfg = sim.config;
    cfg.filter.states.accel_temp = states;
    derive_device_settings(cfg);
    cfg.devices.imu_calibration_file.clear();
    const runtime::LogInputs log = runtime::read_log_inputs(cfg, path);
    ASSERT_GT(log.inputs.imu.size(), 50000u);
    const ThermalModel& model = log.calibration.accel_thermal;
    ASSERT_GT(model.order, 0);
    // The last 10 000 samples, warm: the bias there is what a wrong count of
    // compensations would show.
    Eigen::Vector3d diff = Eigen::Vector3d::Zero(), bias = Eigen::Vector3d::Zero();
    const std::size_t n = 10000, first = log.inputs.imu.size() - n;
    for (std::size_t k = first; k < log.inputs.imu.size(); ++k) {
      const ImuSample& decoded = log.inputs.imu[k];
      ImuSample expected = sim.imu[k];
      ASSERT_EQ(decoded.t_ns, expected.t_ns);
      bias += model.bias(expected.temp_a_C) / n;
      if (!states) compensate_thermal(expected, model, 0.0);
      diff += (decoded.f_b_mps2 - expected.f_b_mps2) / n;
    }
    EXPECT_GT(bias.cwiseAbs().maxCoeff(), 3e-3) << "the test needs a warm IMU";
    EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-4) << (states ? "states on" : "states off") << ": "
                                                << diff.transpose();
  }
  std::filesystem::remove(path);
}

// A recording cut short by a crash still runs, and says where it was torn.
TEST(RawPath, TornRecordingDecodesEveryCompleteRecord) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("van"), 2, 20.0);
  const std::string path = NAVD_BINARY_DIR "/tests/accuracy/raw_torn.navlog";
  sim::write_raw_navlog(sim, path);
  const auto size = std::filesystem::file_size(path);
  std::filesystem::resize_file(path, size - 37);
  NavdConfig cfg = sim.config;
  cfg.devices.imu_calibration_file.clear();
  const runtime::LogInputs log = runtime::read_log_inputs(cfg, path);
  const auto torn = std::find_if(log.warnings.begin(), log.warnings.end(), [](const std::string& w) {
    return w.find("torn tail") != std::string::npos;
  });
  EXPECT_NE(torn, log.warnings.end()) << "no torn-tail warning";
  EXPECT_GE(log.inputs.imu.size() + 30, sim.imu.size());
  EXPECT_GE(log.inputs.gps.size() + 1, sim.gps.size());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace navd::test

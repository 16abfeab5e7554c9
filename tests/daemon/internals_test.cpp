// The daemon's parts in-process: the recorder's record queue, the STATUS
// quantile window, the decode-error sum, the GPS time the filter loop
// carries to NAV, the state file (save, load, inflation, missing and
// corrupt files) and the Navigator's warm start from it.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "daemon/filter_loop.h"
#include "daemon/record_queue.h"
#include "daemon/sensor_thread.h"
#include "daemon/window_stats.h"
#include "drivers/gps/gps_decoder.h"
#include "runtime/log_inputs.h"
#include "runtime/magnetic_setup.h"
#include "runtime/state_file.h"
#include "tests/support/temp_dir.h"
#include "tests/support/van_drive.h"

namespace navd::test {
namespace {

using daemon::RecordQueue;

TEST(NavdRecordQueue, RecordsComeOutAsTheyWentInAndWhatDoesNotFitIsCounted) {
  RecordQueue q(100);
  const std::uint8_t a[] = {1, 2, 3}, b[40] = {9};
  q.record({1, drv::RecordKind::SerialBytes, 111, a, sizeof a});
  q.record({2, drv::RecordKind::ModbusRegisters, 222, b, sizeof b});
  q.record({3, drv::RecordKind::CanFrame, 333, b, sizeof b});  // no room: dropped, not waited for
  EXPECT_EQ(q.drops(), 1u);
  drv::RawRecord r;
  std::vector<std::uint8_t> payload;
  ASSERT_TRUE(q.pop(r, payload));
  EXPECT_EQ(r.stream, 1);
  EXPECT_EQ(r.kind, drv::RecordKind::SerialBytes);
  EXPECT_EQ(r.t_ns, 111);
  EXPECT_EQ(std::vector<std::uint8_t>(r.data, r.data + r.size), std::vector<std::uint8_t>(a, a + 3));
  ASSERT_TRUE(q.pop(r, payload));
  EXPECT_EQ(r.stream, 2);
  EXPECT_EQ(r.size, sizeof b);
  EXPECT_EQ(r.data[0], 9);
  EXPECT_FALSE(q.pop(r, payload));
  q.record({3, drv::RecordKind::CanFrame, 333, b, sizeof b});  // room again
  EXPECT_TRUE(q.pop(r, payload));
  EXPECT_EQ(q.drops(), 1u);
}

TEST(NavdWindowStats, QuantilesOfTheLastWindowOnly) {
  daemon::WindowStats w(100);
  EXPECT_TRUE(std::isnan(w.quantile(0.5)));
  for (int i = 0; i < 1000; ++i) w.add(i < 900 ? 1000.0 : static_cast<double>(i - 900));  // the last 100: 0..99
  EXPECT_EQ(w.size(), 100u);
  EXPECT_EQ(w.quantile(0.5), 49.0);
  EXPECT_EQ(w.quantile(0.99), 98.0);
  EXPECT_EQ(w.quantile(1.0), 99.0);
}

TEST(NavdDecodeErrors, SumsTheCountersOfUndecodableInput) {
  drv::gps::GpsDecoder d(drv::gps::GpsDecoderConfig{});
  const std::string bad = "$GPGGA,1*00\r\n$GPRMC,2*00\r\n";  // two checksum errors
  const drv::RawRecord r{1, drv::RecordKind::SerialBytes, 1, reinterpret_cast<const std::uint8_t*>(bad.data()),
                         bad.size()};
  drv::SampleSink none;
  d.feed(r, none);
  EXPECT_EQ(daemon::decode_error_count(d), 2u);
}

TEST(NavdFilterLoop, GpsTimeAtAMonotonicTimeFollowsTheNewestGpsSample) {
  const NavdConfig cfg;
  daemon::SensorQueues q(daemon::QueueSizes{});
  NavdConfig c = cfg;
  c.filter.mag.mode = MagMode::Off;
  daemon::FilterLoop loop(c, nullptr, false, {}, q);
  EXPECT_FALSE(loop.gps_time_at(0).valid);
  drv::GpsReading g;
  g.payload.t_ns = 5'000'000'000;
  g.payload.has_gps_time = true;
  g.payload.gps_time_ns = 1'400'000'000'000'000'000;
  g.payload.leap_s = 18;
  q.gps.push(g);
  loop.tick();
  const runtime::GpsTime t = loop.gps_time_at(5'250'000'000);
  EXPECT_TRUE(t.valid);
  EXPECT_EQ(t.gps_ns, 1'400'000'000'250'000'000);
  EXPECT_EQ(t.leap_s, 18);
}

SensorErrors example_errors(const StateLayout& L) {
  SensorErrors e;
  e.n = L.n() - kNavErrorStates;
  e.x = StateVector::LinSpaced(e.n, 1e-3, 2e-3);
  Eigen::MatrixXd A = Eigen::MatrixXd::Random(e.n, e.n);
  e.P = A * A.transpose() * 1e-6 + Eigen::MatrixXd::Identity(e.n, e.n) * 1e-8;
  return e;
}

StateSelection some_states() {
  StateSelection s;
  s.accel_scale = s.gyro_scale = s.mag_bias = true;
  return s;
}

TEST(NavdStateFile, SavedErrorsLoadBackWithTheCovarianceInflated) {
  TempDir dir;
  const StateLayout L(some_states());
  const SensorErrors e = example_errors(L);
  runtime::save_state_file(dir.file("s"), e, L);
  const runtime::StateFileLoad r = runtime::load_state_file(dir.file("s"), L, 4.0);
  ASSERT_TRUE(r.errors) << r.problem;
  EXPECT_EQ(r.errors->n, e.n);
  EXPECT_EQ(r.errors->x, e.x);  // %.17g: exact
  EXPECT_EQ(r.errors->P, (e.P * 4.0).eval());
}

TEST(NavdStateFile, MissingCorruptAndOtherLayoutsAreReportedAndGiveNothing) {
  TempDir dir;
  const StateLayout L(some_states());
  EXPECT_EQ(runtime::load_state_file(dir.file("none"), L, 4.0).problem, "missing");
  runtime::save_state_file(dir.file("s"), example_errors(L), L);
  std::ifstream in(dir.file("s"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto with = [&](const std::string& name, const std::string& content) {
    std::ofstream(dir.file(name)) << content;
    return runtime::load_state_file(dir.file(name), L, 4.0);
  };
  const runtime::StateFileLoad cut = with("cut", text.substr(0, text.size() / 2));
  EXPECT_FALSE(cut.errors);
  EXPECT_NE(cut.problem.find("line "), std::string::npos) << cut.problem;
  const runtime::StateFileLoad garbage = with("garbage", "\x7f" "ELF binary junk\n");
  EXPECT_FALSE(garbage.errors);
  EXPECT_NE(garbage.problem.find("line 1: not a navd state file"), std::string::npos) << garbage.problem;
  std::string nan = text;
  const std::size_t first_state = nan.find('\n', nan.find('\n') + 1) + 1;
  const std::size_t space = nan.find(' ', first_state);
  nan.replace(space + 1, nan.find('\n', space) - space - 1, "nan");
  EXPECT_FALSE(with("nan", nan).errors);
  const runtime::StateFileLoad other = runtime::load_state_file(dir.file("s"), StateLayout(StateSelection{}), 4.0);
  EXPECT_FALSE(other.errors);
  EXPECT_NE(other.problem.find("sensor states"), std::string::npos) << other.problem;
}

// The van drive's samples until the Navigator aligns.
bool push_until_aligned(Navigator& nav, const runtime::RunInputs& in) {
  std::size_t ig = 0, im = 0;
  for (const ImuSample& s : in.imu) {
    for (; ig < in.gps.size() && in.gps[ig].t_rx_ns <= s.t_ns; ++ig) nav.push_gps(in.gps[ig]);
    for (; im < in.mag.size() && in.mag[im].t_ns <= s.t_ns; ++im) nav.push_mag(in.mag[im]);
    nav.push_imu(s);
    if (nav.aligned()) return true;
  }
  return false;
}

TEST(NavdWarmStart, AlignmentStartsFromTheImportedSensorErrorsElseFromZero) {
  NavdConfig cfg = load_config(van_drive_dir() + "/navd.toml");
  const runtime::LogInputs log = runtime::read_log_inputs(cfg, van_drive_dir() + "/raw.navlog");
  cfg = runtime::config_for_decoded(cfg, log.calibration);
  const MagneticReference ref = runtime::magnetic_reference(cfg.filter);
  Navigator cold(cfg.filter, &ref);
  EXPECT_EQ(cold.sensor_errors().n, 0);  // nothing before alignment
  ASSERT_TRUE(push_until_aligned(cold, log.inputs));
  const SensorErrors c = cold.sensor_errors();
  ASSERT_GT(c.n, 0);

  SensorErrors saved = example_errors(cold.layout());
  Navigator warm(cfg.filter, &ref);
  ASSERT_TRUE(warm.set_initial_sensor_errors(saved));
  ASSERT_TRUE(push_until_aligned(warm, log.inputs));
  const SensorErrors w = warm.sensor_errors();
  const StateLayout& L = warm.layout();
  for (int i = 0; i < w.n; ++i) {
    const std::string name = L.state_name(kNavErrorStates + i);
    const bool temperature = L.has(Block::AccelTemp) && kNavErrorStates + i >= L.at(Block::AccelTemp) &&
                             kNavErrorStates + i < L.at(Block::AccelTemp) + 3;
    if (temperature) {
      EXPECT_EQ(w.x(i), c.x(i)) << name << ": the temperature states start from the sensors";
      continue;
    }
    EXPECT_EQ(w.x(i), saved.x(i)) << name;
    EXPECT_EQ(w.P(i, i), saved.P(i, i)) << name;
    EXPECT_NE(w.x(i), c.x(i)) << name;
  }
  // Not usable: refused, nothing changes.
  SensorErrors bad = saved;
  bad.P(0, 0) = -1.0;
  Navigator other(cfg.filter, &ref);
  EXPECT_FALSE(other.set_initial_sensor_errors(bad));
  EXPECT_FALSE(warm.set_initial_sensor_errors(saved));  // already aligned
}

}  // namespace
}  // namespace navd::test

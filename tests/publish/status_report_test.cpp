// The STATUS datagram: every table the daemon fills comes out under its
// documented name, unknowns as null, and a full report fits its buffer.
#include "runtime/status_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "publish_fixture.h"
#include "runtime/solution_csv.h"

namespace navd::runtime {
namespace {

using nlohmann::json;

json status_json(const StatusReport& r) {
  static char buf[8192];
  const std::size_t n = encode_status(r, "navd", buf, sizeof buf);
  EXPECT_GT(n, 0u);
  return json::parse(buf, buf + n);
}

StatusReport filled_report() {
  StatusReport r;
  r.t_ns = 5'000'000'000;
  r.time = test::known_time();
  r.mode = NavStatus::Coasting;
  r.uptime_s = 42.0;
  r.sensors[0] = {"imu", 200.0, 0.004, 0, false, 0, kUnknown};
  r.sensors[1] = {"gps", 0.0, 31.5, 17, true, 2, kUnknown, true};
  r.sensors[2] = {"mag", 50.0, 0.02, 1, false, 0, 23.75};
  r.n_sensors = 3;
  r.queues[0] = {"imu", 1024, 12, 0};
  r.queues[1] = {"rec.gps", 256, 256, 9};
  r.n_queues = 2;
  r.filter.imu_samples = 8400;
  r.filter.gps_late = 3;
  r.filter.iterations = 777;
  r.filter.fused[static_cast<int>(MeasType::GpsPos)] = 41;
  r.filter.rejected[static_cast<int>(MeasType::MagVector)] = 5;
  r.recorder.state = "stopped_disk_full";
  std::strcpy(r.recorder.file, "/var/lib/navd/rec/drive-0001.navlog");
  r.recorder.bytes = 123456789;
  r.recorder.drops = 4;
  r.recorder.rotations = 3;
  r.daemon = {1.25, 0.8, 4.75, 0.12, 0.31};
  return r;
}

TEST(StatusReport, SensorsQueuesRecorderAndDaemonFigures) {
  const json j = status_json(filled_report());
  EXPECT_EQ(j["class"], "STATUS");
  EXPECT_EQ(j["navd_schema"], kNavdSchema);
  EXPECT_EQ(j["navd_mode"], "coasting");
  EXPECT_EQ(j["time"], "2026-12-17T06:30:15.250Z");
  ASSERT_EQ(j["sensors"].size(), 3u);
  EXPECT_EQ(j["sensors"][0]["name"], "imu");
  EXPECT_EQ(j["sensors"][0]["rate_hz"].get<double>(), 200.0);
  EXPECT_TRUE(j["sensors"][0]["temperature_C"].is_null());
  EXPECT_EQ(j["sensors"][1]["age_s"].get<double>(), 31.5);
  EXPECT_EQ(j["sensors"][1]["decode_errors"], 17);
  EXPECT_EQ(j["sensors"][1]["stale"], true);
  EXPECT_EQ(j["sensors"][1]["stalled"], true);
  EXPECT_EQ(j["sensors"][0]["stalled"], false);
  EXPECT_EQ(j["sensors"][1]["reconnects"], 2);
  EXPECT_EQ(j["sensors"][2]["temperature_C"].get<double>(), 23.75);
  ASSERT_EQ(j["queues"].size(), 2u);
  EXPECT_EQ(j["queues"][1]["name"], "rec.gps");
  EXPECT_EQ(j["queues"][1]["capacity"], 256);
  EXPECT_EQ(j["queues"][1]["high_water"], 256);
  EXPECT_EQ(j["queues"][1]["drops"], 9);
  EXPECT_EQ(j["filter"]["imu_samples"], 8400);
  EXPECT_EQ(j["filter"]["gps_late"], 3);
  EXPECT_EQ(j["filter"]["iterations"], 777);
  EXPECT_EQ(j["filter"]["fused"]["gps_pos"], 41);
  EXPECT_EQ(j["filter"]["rejected"]["mag"], 5);
  EXPECT_EQ(j["filter"]["fused"].size(), static_cast<std::size_t>(kMeasTypeCount));
  EXPECT_EQ(j["recorder"]["state"], "stopped_disk_full");
  EXPECT_EQ(j["recorder"]["file"], "/var/lib/navd/rec/drive-0001.navlog");
  EXPECT_EQ(j["recorder"]["bytes"], 123456789);
  EXPECT_EQ(j["recorder"]["drops"], 4);
  EXPECT_EQ(j["recorder"]["rotations"], 3);
  EXPECT_EQ(j["daemon"]["cpu_percent"].get<double>(), 1.25);
  EXPECT_EQ(j["daemon"]["latency_p50_ms"].get<double>(), 0.8);
  EXPECT_EQ(j["daemon"]["latency_p99_ms"].get<double>(), 4.75);
  EXPECT_EQ(j["daemon"]["tick_jitter_p50_ms"].get<double>(), 0.12);
  EXPECT_EQ(j["daemon"]["tick_jitter_p99_ms"].get<double>(), 0.31);
  EXPECT_EQ(j["daemon"]["uptime_s"].get<double>(), 42.0);
}

TEST(StatusReport, UnknownFiguresAreNull) {
  const json j = status_json(StatusReport{});
  EXPECT_TRUE(j["daemon"]["cpu_percent"].is_null());
  EXPECT_TRUE(j["daemon"]["latency_p99_ms"].is_null());
  EXPECT_TRUE(j["time"].is_null());
  EXPECT_TRUE(j["sensors"].empty());
  EXPECT_EQ(j["recorder"]["state"], "off");
}

TEST(StatusReport, SensorErrorsAreTheActiveSensorStatesWithSigmas) {
  StateSelection sel;
  sel.accel_bias = sel.gyro_bias = sel.mag_bias = true;
  const StateLayout L(sel);
  Solution s = test::known_solution();
  s.estimate.imu.b_a_mps2 = {0.01, -0.02, 0.03};
  s.estimate.imu.b_g_radps = {1e-5, 2e-5, -3e-5};
  s.estimate.mag_bias_b_nT = {120.0, -80.0, 15.0};
  s.sigma = StateVector::LinSpaced(L.n(), 0.5, 0.5 * L.n());
  StatusReport r;
  set_sensor_errors(s, L, r);
  ASSERT_EQ(r.n_sensor_errors, 9);
  const json j = status_json(r);
  const std::vector<std::string> names = parameter_columns(L);
  ASSERT_EQ(j["sensor_errors"].size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(j["sensor_errors"][i]["name"], names[i]);
  EXPECT_EQ(j["sensor_errors"][1]["name"], "bias_ay_mps2");
  EXPECT_NEAR(j["sensor_errors"][1]["value"].get<double>(), -0.02, 1e-9);
  EXPECT_NEAR(j["sensor_errors"][1]["sigma"].get<double>(), s.sigma(L.at(Block::AccelBias) + 1), 1e-9);
  EXPECT_EQ(j["sensor_errors"][8]["name"], "magbias_z_nT");
  EXPECT_NEAR(j["sensor_errors"][8]["value"].get<double>(), 15.0, 1e-9);
  EXPECT_NEAR(j["sensor_errors"][8]["sigma"].get<double>(), s.sigma(L.at(Block::MagBias) + 2), 1e-9);
}

TEST(StatusReport, FullTablesFitTheDocumentedBuffer) {
  StateSelection all;
  all.accel_scale = all.accel_nonorth = all.gyro_scale = all.gyro_misalign = all.accel_temp = true;
  all.mag_bias = all.lever_arm = all.gps_time_offset = all.mount = true;
  const StateLayout L(all);
  Solution s = test::known_solution();
  s.sigma = StateVector::Constant(L.n(), -1.234567891e-3);
  s.estimate.imu.b_a_mps2.setConstant(-1.234567891e-3);
  StatusReport r = filled_report();
  set_sensor_errors(s, L, r);
  for (auto& e : r.sensors) e = {"a-long-sensor-name", 1234.5, 9999.999, 1'000'000'000, true, 99999, -40.0};
  for (auto& q : r.queues) q = {"a-long-queue-name", 1 << 20, 1 << 20, 1'000'000'000'000};
  r.n_sensors = kMaxStatusSensors;
  r.n_queues = kMaxStatusQueues;
  for (auto& n : r.filter.fused) n = 1'000'000'000'000;
  std::memset(r.recorder.file, 'x', sizeof r.recorder.file - 1);
  const json j = status_json(r);
  EXPECT_EQ(j["sensor_errors"].size(), static_cast<std::size_t>(L.n() - 9));
  EXPECT_EQ(j["queues"].size(), static_cast<std::size_t>(kMaxStatusQueues));
}

TEST(StatusReport, NamesAreEscaped) {
  StatusReport r;
  r.sensors[0].name = "gps \"a\"\\b\n";
  r.n_sensors = 1;
  EXPECT_EQ(status_json(r)["sensors"][0]["name"], "gps \"a\"\\b\n");
}

}  // namespace
}  // namespace navd::runtime

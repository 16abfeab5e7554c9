// Faults on the end-to-end setup of live_drive.h, each with what navd must
// do about it: the GPS unplugged for 30 s (coasting, then aided again), the
// ADC card's Modbus server hung for 5 s (reconnects, then aided again),
// garbage on the GPS line (counted, the solution unaffected), a CAN
// interface that does not exist (reported, the other sensors run), the wall
// clock stepped (nothing changes: navd runs on CLOCK_MONOTONIC), and the GPS
// queue flooded (drops counted, the filter thread keeps its rate).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <regex>
#include <thread>

#include "drivers/transport/clock.h"
#include "tests/e2e/live_drive.h"
#include "tests/e2e/pty_relay.h"
#include "tests/e2e/tcp_proxy.h"
#include "tests/replay/simulated_drive.h"
#include "tests/support/file_bytes.h"

namespace navd::test {
namespace {

const char* const kModbusMag = "[raw]\nmag_frames = \"modbus\"\n";

void sleep_until(std::int64_t mono_ns) {
  const timespec ts{static_cast<time_t>(mono_ns / 1'000'000'000), static_cast<long>(mono_ns % 1'000'000'000)};
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

double recording_time(const LiveDrive& live, const Received& nav) {
  return nav.j.value("t_mono_s", 0.0) - live.clock_offset_s();
}

// The NAV datagrams whose solution time (recording time) lies in [from, to).
std::vector<Received> nav_between(const LiveDrive& live, double from_s, double to_s) {
  std::vector<Received> out;
  for (Received& r : of_class(live.udp().json(), "NAV"))
    if (recording_time(live, r) >= from_s && recording_time(live, r) < to_s) out.push_back(std::move(r));
  return out;
}

// The STATUS datagrams that arrived while the recording time was in [from, to).
std::vector<Received> status_between(const LiveDrive& live, double from_s, double to_s) {
  std::vector<Received> out;
  for (Received& r : of_class(live.udp().json(), "STATUS"))
    if (r.t_rx_ns >= live.mono_ns(from_s) && r.t_rx_ns < live.mono_ns(to_s)) out.push_back(std::move(r));
  return out;
}

std::string modes(const std::vector<Received>& nav) {
  std::map<std::string, int> n;
  for (const Received& r : nav) ++n[r.j.value("navd_mode", "?")];
  std::string s;
  for (const auto& [m, k] : n) s += m + " " + std::to_string(k) + "  ";
  return s;
}

bool all_in_mode(const std::vector<Received>& nav, const std::vector<std::string>& allowed) {
  return !nav.empty() && std::all_of(nav.begin(), nav.end(), [&](const Received& r) {
           return std::find(allowed.begin(), allowed.end(), r.j.value("navd_mode", "")) != allowed.end();
         });
}

// Plays the drive to its end, stops navd with SIGTERM (exit 0 within 1 s).
void finish(LiveDrive& live, double duration_s) {
  std::string report;
  ASSERT_EQ(live.wait_replay(duration_s + 30.0, &report), 0) << report;
  ASSERT_TRUE(live.navd().running()) << live.navd().log();
  EXPECT_LT(live.navd().stop(SIGTERM), 1.0);
  EXPECT_TRUE(live.navd().exited_cleanly()) << live.navd().wait_status() << live.navd().log();
}

// What navd published over [from, until) (recording time) is as accurate as
// the offline run of the same bytes over the same window (navtool run
// --log): within 10 % of its RMS (these windows lie before the attitude
// has converged, where the errors are tenths of a degree) plus the
// real-time slack of the end-to-end test.
void expect_as_offline(const LiveDrive& live, const std::string& drive_dir, double from_s,
                       double until_s = 1e300) {
  const post::EvalResult e = evaluate_nav(live.udp().json(), drive_dir, live.clock_offset_s(), from_s, until_s);
  const post::EvalResult offline = offline_eval(drive_dir, from_s, until_s);
  std::cout << "live:\n" << post::format_table(e) << "offline, the same window:\n" << post::format_table(offline);
  EXPECT_GE(e.epochs.size(), static_cast<std::size_t>(0.95 * offline.epochs.size() / 20));  // 10 of 200 Hz
  for (std::size_t i = 0; i < 9; ++i)
    EXPECT_LE(e.stats[i].rms, 1.1 * offline.stats[i].rms + kRealTimeSlack[i / 3])
        << post::error_component_names()[i];
}

// navd's GPS through a relay of the replay's pty that the test controls.
LiveOptions relayed_gps(const TempDir& dir, std::unique_ptr<PtyRelay>& relay) {
  LiveOptions o;
  o.gps_path = dir.file("gps");
  o.edit_config = [&dir, &relay](NavdConfig&) {
    relay = std::make_unique<PtyRelay>(dir.file("replay-gps"), dir.file("gps"));
  };
  return o;
}

// Waits for READY=1, switches `fault` on over [from, to) of recording time,
// plays the drive to its end and stops navd (finish()); returns the newest
// STATUS from before the fault.
nlohmann::json with_fault(LiveDrive& live, double duration_s, double from_s, double to_s,
                          const std::function<void(bool on)>& fault) {
  EXPECT_TRUE(live.notify().wait_for("READY=1", 10.0)) << live.navd().log();
  sleep_until(live.mono_ns(from_s));
  const nlohmann::json before = status_at(of_class(live.udp().json(), "STATUS"), drv::monotonic_ns());
  fault(true);
  sleep_until(live.mono_ns(to_s));
  fault(false);
  finish(live, duration_s);
  return before;
}

TEST(Faults, GpsUnpluggedForThirtySecondsCoastsReportsItAndRecoversToAided) {
  constexpr double kDuration_s = 120.0, kUnplug_s = 65.0, kPlug_s = 95.0;
  SimulatedDrive drive(kDuration_s, kModbusMag);
  TempDir dir;
  std::unique_ptr<PtyRelay> relay;
  LiveDrive live(dir, drive.file("drive"), relayed_gps(dir, relay));
  with_fault(live, kDuration_s, kUnplug_s, kPlug_s, [&](bool on) { on ? relay->unplug() : relay->plug(); });

  // Coasting from 2 s after the last fix (kCoastingAfterGps_ns) to the plug.
  const std::vector<Received> before = nav_between(live, kUnplug_s - 10.0, kUnplug_s);
  const std::vector<Received> during = nav_between(live, kUnplug_s + 2.5, kPlug_s);
  EXPECT_TRUE(all_in_mode(before, {"aided"})) << modes(before);
  EXPECT_TRUE(all_in_mode(during, {"coasting"})) << modes(during);
  EXPECT_GE(during.size(), 0.95 * 10 * (kPlug_s - kUnplug_s - 2.5)) << "the solution goes on without GPS";
  for (const Received& r : during) EXPECT_EQ(r.j.value("status", 0), 5) << "gpsd: dead reckoning";
  // The GPS reported stale while it is gone, and its reopening counted.
  const std::vector<Received> status_during = status_between(live, kUnplug_s + 3.0, kPlug_s);
  ASSERT_FALSE(status_during.empty());
  for (const Received& s : status_during) EXPECT_TRUE(sensor(s.j, "gps").value("stale", false)) << s.j.dump();
  const std::vector<Received> status = of_class(live.udp().json(), "STATUS");
  EXPECT_GE(sensor(status.back().j, "gps").value("reconnects", 0), 1) << status.back().j.dump();

  // Coasting drifts within the outage test's bound, 0.5 m horizontal
  // (tests/accuracy/outage_test.cpp, over a 60 s outage).
  const post::EvalResult end = evaluate_nav(live.udp().json(), drive.file("drive"), live.clock_offset_s(),
                                            kPlug_s - 1.0, kPlug_s);
  ASSERT_FALSE(end.epochs.empty());
  const auto& last = end.epochs.back().error;
  std::cout << "end of the outage: north " << last(0) << " m, east " << last(1) << " m\n";
  EXPECT_LE(std::hypot(last(0), last(1)), 0.5);
  // Aided again within the reopen backoff (at most 5 s) and 2 s, and as
  // accurate as before from 10 s after the plug.
  const std::vector<Received> after = nav_between(live, kPlug_s + 8.0, kDuration_s);
  EXPECT_TRUE(all_in_mode(after, {"aided"})) << modes(after);
  expect_as_offline(live, drive.file("drive"), kPlug_s + 10.0);
}

TEST(Faults, ModbusServerHungForFiveSecondsIsReconnectedAndNavdRecovers) {
  constexpr double kDuration_s = 60.0, kHold_s = 30.0, kRelease_s = 35.0;
  SimulatedDrive drive(kDuration_s, kModbusMag);
  TempDir dir;
  std::unique_ptr<TcpProxy> proxy;
  LiveOptions o;
  o.edit_config = [&](NavdConfig& c) {
    proxy = std::make_unique<TcpProxy>(c.devices.imu_link.port);
    c.devices.imu_link.port = proxy->port();
  };
  LiveDrive live(dir, drive.file("drive"), o);
  with_fault(live, kDuration_s, kHold_s, kRelease_s, [&](bool on) { proxy->hold(on); });

  // No IMU, no solution; the card stale while it does not answer.
  const std::vector<Received> status_during = status_between(live, kHold_s + 1.5, kRelease_s);
  ASSERT_FALSE(status_during.empty());
  for (const Received& s : status_during) EXPECT_TRUE(sensor(s.j, "imu").value("stale", false)) << s.j.dump();
  EXPECT_LE(nav_between(live, kHold_s + 0.5, kRelease_s).size(), 10u);
  // Before the replay ends (its server then goes away).
  const nlohmann::json last = status_between(live, kDuration_s - 5.0, kDuration_s - 1.0).back().j;
  EXPECT_GE(sensor(last, "imu").value("reconnects", 0), 1) << last.dump();
  EXPECT_GE(proxy->connections(), 2) << "navd connected again";
  EXPECT_FALSE(sensor(last, "imu").value("stale", true)) << last.dump();
  // Aided again within seconds and as accurate as before. The filter
  // coasts until the first fix after the gap is fused on its delayed
  // horizon; on a loaded CI machine that once took past 3 s (one coasting
  // NAV at 38 s), so the mode is checked from 5 s after the release.
  const std::vector<Received> after = nav_between(live, kRelease_s + 3.0, kDuration_s);
  EXPECT_GE(after.size(), 0.95 * 10 * (kDuration_s - kRelease_s - 3.0));
  const std::vector<Received> settled = nav_between(live, kRelease_s + 5.0, kDuration_s);
  EXPECT_TRUE(all_in_mode(settled, {"aided"})) << modes(settled);
  expect_as_offline(live, drive.file("drive"), kRelease_s + 3.0);
}

TEST(Faults, GarbageOnTheGpsLineIsCountedAndTheSolutionIsUnaffected) {
  constexpr double kDuration_s = 60.0, kFrom_s = 20.0, kTo_s = 50.0;
  SimulatedDrive drive(kDuration_s, kModbusMag);
  TempDir dir;
  std::unique_ptr<PtyRelay> relay;
  LiveDrive live(dir, drive.file("drive"), relayed_gps(dir, relay));
  const nlohmann::json clean = with_fault(live, kDuration_s, kFrom_s, kTo_s, [&](bool on) { relay->garbage(on); });

  EXPECT_EQ(sensor(clean, "gps").value("decode_errors", -1), 0) << clean.dump();
  const nlohmann::json last = of_class(live.udp().json(), "STATUS").back().j;
  // Every spoilt copy fails its checksum; the random bytes after it count too.
  EXPECT_GE(sensor(last, "gps").value("decode_errors", 0), static_cast<long>(relay->spoilt())) << last.dump();
  EXPECT_GT(relay->spoilt(), 0.9 * 10 * (kTo_s - kFrom_s));
  const int fused_before = clean["filter"]["fused"].value("gps_pos", 0);
  const int fused = last["filter"]["fused"].value("gps_pos", 0) - fused_before;
  EXPECT_GE(fused, 0.98 * 10 * (kDuration_s - kFrom_s)) << "every real epoch still fused";
  const std::vector<Received> during = nav_between(live, kFrom_s, kTo_s);
  EXPECT_TRUE(all_in_mode(during, {"aided"})) << modes(during);
  expect_as_offline(live, drive.file("drive"), kFrom_s, kTo_s);
}

TEST(Faults, AMissingCanInterfaceIsReportedAndTheOtherSensorsRun) {
  constexpr double kDuration_s = 30.0;
  SimulatedDrive drive(kDuration_s, kModbusMag);
  TempDir dir;
  LiveOptions o;
  o.edit_config = [](NavdConfig& c) {
    c.devices.mag_link.kind = LinkKind::Can;
    c.devices.mag_link.interface = "navdnocan0";
    c.devices.mag.transport = drv::MagTransport::Can;
  };
  LiveDrive live(dir, drive.file("drive"), o);
  ASSERT_TRUE(live.notify().wait_for("READY=1", 10.0)) << live.navd().log();
  finish(live, kDuration_s);

  const std::string log = live.navd().log();
  const std::regex reported("<4>navd: [^\n]*navdnocan0[^\n]*retrying");
  EXPECT_EQ(std::distance(std::sregex_iterator(log.begin(), log.end(), reported), std::sregex_iterator()), 1)
      << log;
  const std::vector<Received> status = status_between(live, 5.0, kDuration_s);
  ASSERT_GE(status.size(), 2u);
  const nlohmann::json &first = status.front().j, &last = status.back().j;
  EXPECT_TRUE(sensor(last, "mag").value("stale", false)) << last.dump();
  for (const char* s : {"imu", "gps"}) {
    EXPECT_FALSE(sensor(last, s).value("stale", true)) << s << " " << last.dump();
    EXPECT_EQ(sensor(last, s).value("reconnects", -1), 0) << s;
  }
  // The IMU at 200 Hz and the GPS at 10 Hz reach the filter all along.
  const double dt = (status.back().t_rx_ns - status.front().t_rx_ns) * 1e-9;
  const double imu = last["filter"].value("imu_samples", 0) - first["filter"].value("imu_samples", 0);
  const double gps = last["filter"].value("gps_received", 0) - first["filter"].value("gps_received", 0);
  EXPECT_NEAR(imu / dt, 200.0, 10.0);
  EXPECT_NEAR(gps / dt, 10.0, 1.0);
  EXPECT_EQ(last["filter"].value("mag_received", -1), 0);
}

TEST(Faults, AWallClockStepChangesNothing) {
  constexpr double kDuration_s = 60.0, kFrom_s = 30.0;
  SimulatedDrive drive(kDuration_s, kModbusMag);
  TempDir dir;
  LiveOptions o;
  // An hour forward 20 s after navd starts (before the alignment ends), two
  // hours back at 40 s.
  o.navd_env = {{"LD_PRELOAD", NAVD_WALL_CLOCK_STEP_LIB},
                {"NAVD_TEST_STEP_S", "3600"},
                {"NAVD_TEST_STEP_AT_S", "20"},
                {"NAVD_TEST_STEP_MARK", dir.file("step-mark")}};
  LiveDrive live(dir, drive.file("drive"), o);
  ASSERT_TRUE(live.notify().wait_for("READY=1", 10.0)) << live.navd().log();
  finish(live, kDuration_s);
  ASSERT_EQ(read_file(dir.file("step-mark")).rfind("loaded\n", 0), 0u) << "the step library was not preloaded";
  std::cout << read_file(dir.file("step-mark"));

  // The solution runs on across both steps at its rate, without a jump: the
  // spacing of its monotonic times stays that of 10 Hz (a wall-clock stamp
  // would jump by an hour), bar the odd late tick on this shared machine.
  const std::vector<Received> nav = nav_between(live, 15.0, kDuration_s);
  ASSERT_GE(nav.size(), 0.98 * 10 * (kDuration_s - 15.0));
  std::size_t on_rate = 0;
  for (std::size_t i = 1; i < nav.size(); ++i) {
    const double dt = recording_time(live, nav[i]) - recording_time(live, nav[i - 1]);
    EXPECT_GT(dt, 0.0) << "at " << recording_time(live, nav[i]) << " s";
    EXPECT_LT(dt, 0.3) << "at " << recording_time(live, nav[i]) << " s";
    on_rate += std::abs(dt - 0.1) < 0.01;
  }
  EXPECT_GE(on_rate, 0.98 * (nav.size() - 1));
  EXPECT_TRUE(all_in_mode(nav, {"aided"})) << modes(nav);
  // Before the replay ends (its servers and ptys then go away).
  const nlohmann::json last = status_between(live, kDuration_s - 5.0, kDuration_s - 1.0).back().j;
  for (const char* s : {"imu", "gps", "mag"}) {
    EXPECT_FALSE(sensor(last, s).value("stale", true)) << s;
    EXPECT_EQ(sensor(last, s).value("reconnects", -1), 0) << s;
  }
  EXPECT_EQ(last["filter"].value("numerical_faults", -1), 0);
  // The systemd watchdog went on: a ping a second, 2 s watchdog.
  EXPECT_GE(pings(live.notify().got()), static_cast<std::size_t>(0.9 * kDuration_s)) << live.notify().got();
  expect_as_offline(live, drive.file("drive"), kFrom_s);
}

TEST(Faults, AFloodedGpsQueueCountsItsDropsAndTheFilterKeepsItsRate) {
  constexpr double kDuration_s = 60.0, kFrom_s = 30.0, kTo_s = 40.0;
  SimulatedDrive drive(kDuration_s, kModbusMag);
  TempDir dir;
  std::unique_ptr<PtyRelay> relay;
  LiveDrive live(dir, drive.file("drive"), relayed_gps(dir, relay));
  const nlohmann::json clean = with_fault(live, kDuration_s, kFrom_s, kTo_s, [&](bool on) { relay->flood(on); });

  std::cout << relay->flooded() << " copies of a GPS epoch flooded in " << kTo_s - kFrom_s << " s\n";
  EXPECT_EQ(queue(clean, "gps").value("drops", -1), 0) << clean.dump();
  const nlohmann::json last = of_class(live.udp().json(), "STATUS").back().j;
  std::cout << "queues at the end: " << last["queues"].dump() << "\n";
  EXPECT_GT(queue(last, "gps").value("drops", 0), 0) << last.dump();
  EXPECT_EQ(queue(last, "gps").value("high_water", 0), queue(last, "gps").value("capacity", -1));
  EXPECT_EQ(queue(last, "imu").value("drops", -1), 0) << "the filter thread kept draining the IMU";
  // The filter thread's rate: NAV at 10 Hz throughout, each sent within a
  // filter period or two of its solution's time.
  const std::vector<Received> during = nav_between(live, kFrom_s, kTo_s + 1.0);
  EXPECT_GE(during.size(), static_cast<std::size_t>(0.98 * 10 * (kTo_s + 1.0 - kFrom_s)));
  std::vector<double> delay_ms;
  for (const Received& r : during) delay_ms.push_back(r.t_rx_ns * 1e-6 - r.j.value("t_mono_s", 0.0) * 1e3);
  std::sort(delay_ms.begin(), delay_ms.end());
  ASSERT_FALSE(delay_ms.empty());
  const double p99 = delay_ms[static_cast<std::size_t>(0.99 * (delay_ms.size() - 1))];
  std::cout << "NAV sent after its solution time, during the flood: median " << delay_ms[delay_ms.size() / 2]
            << " ms, p99 " << p99 << " ms\n";
  // A filter thread that fell behind would build a backlog that grows over
  // the flood's 10 s; without one the delay stays the clean run's (the ring
  // read's 15 ms and a tick's 5 ms; p99 22 ms in the end-to-end test), bar
  // this shared machine's scheduling.
  EXPECT_LE(p99, 60.0);
  for (std::size_t i = 1; i < during.size(); ++i)
    EXPECT_LT(during[i].t_rx_ns - during[i - 1].t_rx_ns, 300'000'000) << "a NAV gap at " << recording_time(live, during[i]);
  const std::vector<Received> after = nav_between(live, kTo_s + 3.0, kDuration_s);
  EXPECT_TRUE(all_in_mode(after, {"aided"})) << modes(after);
}

}  // namespace
}  // namespace navd::test

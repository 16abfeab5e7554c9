// Threads of navd live that stall, on the van drive played by `navtool
// replay` (replay_rig.h), with a NOTIFY_SOCKET and WATCHDOG_USEC of the
// test's own. A thread is stalled for real, and alone, by ptrace
// (tests/support/thread_stall.h), as a bug that blocks it would:
//   - the filter thread: its pings stop, so systemd's watchdog restarts navd
//     (a ping sent from any other thread, or from a timer, would go on);
//     once it runs again, so do the pings;
//   - a driver thread: STATUS says its sensor is stalled and stale, the
//     journal says so once, the other sensors and the pings go on; once it
//     runs again, STATUS and the journal say that too.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "tests/daemon/replay_rig.h"
#include "tests/support/notify_socket.h"
#include "tests/support/thread_stall.h"

namespace navd::test {
namespace {

using json = nlohmann::json;

constexpr const char* kPing = "WATCHDOG=1";
// WatchdogSec of 200 ms: a ping every 100 ms.
constexpr const char* kWatchdogUsec = "200000";

void sleep_s(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// navd on the rig with the test's notify socket, once its three sensors
// deliver (a STATUS with none of them stale); false when that never came.
bool start_and_wait_for_data(ReplayRig& rig, const NotifySocket& notify) {
  rig.start_navd("NOTIFY_SOCKET=" + notify.path() + " WATCHDOG_USEC=" + kWatchdogUsec);
  if (!notify.wait_for("READY=1", 20.0)) return false;
  for (int i = 0; i < 40; ++i) {
    const json s = rig.next_status();
    if (s.is_null() || s["sensors"].size() != 3u) continue;
    bool all = true;
    for (const json& e : s["sensors"]) all = all && !e["stale"].get<bool>() && e["rate_hz"].get<double>() > 0.0;
    if (all) return true;
  }
  return false;
}

TEST(NavdWatchdog, PingsStopWhileTheFilterThreadIsStalledAndComeBackWhenItRuns) {
  ReplayRig rig;
  NotifySocket notify(rig.dir.file("notify"));
  ASSERT_TRUE(start_and_wait_for_data(rig, notify)) << notify.got() << read_file(rig.log());
  const std::size_t before = notify.count(kPing);
  sleep_s(1.0);
  EXPECT_GE(notify.count(kPing) - before, 8u) << "a ping every 100 ms while healthy";

  const pid_t filter = thread_named(rig.navd(), "navd-filter");
  ASSERT_GT(filter, 0);
  {
    ThreadStall stall(filter);
    sleep_s(0.2);  // what was sent before the stall reaches the socket's reader
    const std::size_t at_stall = notify.count(kPing);
    sleep_s(1.5);  // systemd would have restarted navd after 200 ms
    EXPECT_EQ(notify.count(kPing), at_stall) << "no ping while the filter thread is stalled";
    EXPECT_TRUE(running(rig.navd()));
  }
  const std::size_t resumed = notify.count(kPing);
  sleep_s(0.5);
  EXPECT_GE(notify.count(kPing) - resumed, 3u) << "pings again once the filter thread runs";
  EXPECT_FALSE(rig.next_status().is_null()) << "STATUS again";
  EXPECT_EQ(stop(rig.navd()), 0) << read_file(rig.log());
}

TEST(NavdDriverStall, AStalledDriverThreadIsReportedAndTheOtherSensorsAndThePingsGoOn) {
  ReplayRig rig;
  NotifySocket notify(rig.dir.file("notify"));
  ASSERT_TRUE(start_and_wait_for_data(rig, notify)) << notify.got() << read_file(rig.log());
  const json clean = rig.next_status();
  ASSERT_EQ(clean["sensors"].size(), 3u) << clean.dump();
  const std::string mag_name = clean["sensors"][2]["name"];
  ASSERT_EQ(mag_name.rfind("mag", 0), 0u) << clean.dump();
  EXPECT_EQ(clean["sensors"][2]["stalled"], false) << clean.dump();

  const pid_t mag = thread_named(rig.navd(), "navd-mag");
  ASSERT_GT(mag, 0);
  json during;
  std::size_t pings_during = 0;
  {
    ThreadStall stall(mag);
    const std::size_t at_stall = notify.count(kPing);
    // Past the 2 s after which a driver thread is stalled, and by more than
    // the main thread's 1 s wake that tells the journal.
    sleep_s(3.5);
    during = rig.next_status();
    pings_during = notify.count(kPing) - at_stall;
  }
  ASSERT_FALSE(during.is_null());
  const json& m = during["sensors"][2];
  EXPECT_EQ(m["stalled"], true) << during.dump();
  EXPECT_EQ(m["stale"], true) << during.dump();
  EXPECT_GT(m["age_s"].get<double>(), 2.0) << during.dump();
  EXPECT_EQ(m["rate_hz"].get<double>(), 0.0) << during.dump();
  // The IMU and the GPS go on at their rates, and so does the filter.
  const json &imu = during["sensors"][0], &gps = during["sensors"][1];
  for (const json* s : {&imu, &gps}) {
    EXPECT_EQ((*s)["stalled"], false) << during.dump();
    EXPECT_EQ((*s)["stale"], false) << during.dump();
    EXPECT_LT((*s)["age_s"].get<double>(), 0.5) << during.dump();
  }
  EXPECT_NEAR(imu["rate_hz"].get<double>(), rig.cfg.filter.imu.rate_hz, 0.2 * rig.cfg.filter.imu.rate_hz);
  EXPECT_NEAR(gps["rate_hz"].get<double>(), 10.0, 3.0) << during.dump();
  EXPECT_GT(during["filter"]["imu_samples"].get<std::int64_t>(), clean["filter"]["imu_samples"].get<std::int64_t>());
  EXPECT_GE(pings_during, 20u) << "the filter thread is fine: its pings go on";

  // Running again: STATUS clears the flags within a report or two.
  bool recovered = false;
  for (int i = 0; i < 6 && !recovered; ++i) {
    const json s = rig.next_status();
    recovered = !s.is_null() && s["sensors"][2]["stalled"] == false && s["sensors"][2]["stale"] == false;
  }
  EXPECT_TRUE(recovered);
  // The journal's news comes on the main thread's 1 s wake, which may follow
  // the STATUS that cleared the flags: wait for it, then stop.
  EXPECT_TRUE(rig.wait_for_log("<5>navd: " + mag_name + ": the driver thread runs again", 3.0))
      << read_file(rig.log());
  EXPECT_EQ(stop(rig.navd()), 0);
  const std::string log = read_file(rig.log());
  EXPECT_NE(log.find("<3>navd: " + mag_name + ": the driver thread has not come back from the device for over 2 s"),
            std::string::npos)
      << log;
}

}  // namespace
}  // namespace navd::test

// navd live as systemd runs it, with a NOTIFY_SOCKET of the test's own: with
// every device missing (a serial port that is not there, a Modbus server that
// does not answer) it still starts, says READY=1, reports each device once
// and keeps retrying; SIGTERM stops it with exit 0 within 1 s and STOPPING=1.
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <thread>

#include "tests/support/file_bytes.h"
#include "tests/support/navd_process.h"
#include "tests/support/notify_socket.h"
#include "tests/support/temp_dir.h"
#include "tests/support/van_drive.h"
#include "tests/transport/pty.h"

namespace navd::test {
namespace {

// The van config with its devices on links that lead nowhere on this machine.
std::string missing_devices_config(const TempDir& dir) {
  std::string c = read_file(van_drive_dir() + "/navd.toml");
  c = std::regex_replace(c, std::regex("host = \"[0-9.]+\""), "host = \"127.0.0.1\"");
  c = std::regex_replace(c, std::regex("port = 502"), "port = 1");  // nothing listens on port 1
  c = std::regex_replace(c, std::regex("path = \"/dev/ttyUSB0\""), "path = \"" + dir.file("no-gps-tty") + "\"");
  c = std::regex_replace(c, std::regex("path = \"/dev/ttyUSB1\""), "path = \"" + dir.file("no-mag-tty") + "\"");
  c = std::regex_replace(c, std::regex("calibration_file = \"calibration.toml\""),
                         "calibration_file = \"" + van_drive_dir() + "/calibration.toml\"");
  const std::string path = dir.file("navd.toml");
  std::ofstream(path) << c;
  return path;
}

TEST(NavdLive, MissingDevicesAreReportedAndRetriedAndSigtermStopsItCleanly) {
  TempDir dir;
  const std::string cfg = missing_devices_config(dir);
  NotifySocket notify(dir.file("notify"));
  NavdProcess navd(cfg, notify.path(), dir.file("stderr"));
  EXPECT_TRUE(notify.wait_for("READY=1", 10.0)) << notify.got() << navd.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // a few reopen attempts
  ASSERT_TRUE(navd.running()) << "navd stopped by itself: " << navd.log();

  const double stop_s = navd.stop(SIGTERM);
  EXPECT_TRUE(navd.exited_cleanly()) << navd.wait_status() << navd.log();
  EXPECT_LT(stop_s, 1.0);
  EXPECT_TRUE(notify.wait_for("STOPPING=1", 1.0)) << notify.got();

  const std::string log = navd.log();
  // Each missing device is reported once, with a journald priority, however
  // often it is retried.
  for (const std::string& device :
       {"serial " + dir.file("no-gps-tty"), "serial " + dir.file("no-mag-tty"), std::string("127.0.0.1:1")}) {
    const std::regex line("<4>navd: [^\n]*" + std::regex_replace(device, std::regex("[.]"), "[.]") +
                          "[^\n]*retrying");
    const auto n = std::distance(std::sregex_iterator(log.begin(), log.end(), line), std::sregex_iterator());
    EXPECT_EQ(n, 1) << device << "\n" << log;
  }
  EXPECT_NE(log.find("<6>navd: stopping on SIGTERM"), std::string::npos) << log;
}

// Serial devices that open (ptys nobody writes to) but never send a byte:
// each is reported once, after its stale limit (2 s), with what to check,
// not silently left stale.
TEST(NavdLive, ADeviceThatOpensButNeverSendsIsReportedOnce) {
  TempDir dir;
  const std::string cfg = missing_devices_config(dir);
  Pty gps, mag;
  gps.link_as(dir.file("no-gps-tty"));
  mag.link_as(dir.file("no-mag-tty"));
  NotifySocket notify(dir.file("notify"));
  NavdProcess navd(cfg, notify.path(), dir.file("stderr"));
  EXPECT_TRUE(notify.wait_for("READY=1", 10.0)) << notify.got() << navd.log();
  std::this_thread::sleep_for(std::chrono::milliseconds(3500));
  navd.stop(SIGTERM);
  const std::string log = navd.log();
  for (const std::string& device : {dir.file("no-gps-tty"), dir.file("no-mag-tty")}) {
    const std::regex line("<4>navd: [^\n]*serial " + std::regex_replace(device, std::regex("[.]"), "[.]") +
                          ": open, but no data since[^\n]*baud rate");
    const auto n = std::distance(std::sregex_iterator(log.begin(), log.end(), line), std::sregex_iterator());
    EXPECT_EQ(n, 1) << device << "\n" << log;
  }
}

// A notify socket whose reader has stopped reading: the watchdog pings fill
// its queue (a unix datagram socket holds a few), and a filter thread that
// blocked on the next one would publish nothing more and never stop. navd's
// pings do not block: SIGTERM still stops it within 1 s, exit 0.
TEST(NavdLive, ANotifySocketNobodyReadsNeverStallsTheFilterThread) {
  TempDir dir;
  const std::string cfg = missing_devices_config(dir);
  const std::string path = dir.file("notify");
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  path.copy(a.sun_path, sizeof a.sun_path - 1);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  // WatchdogSec of 10 ms: a ping every 5 ms, hundreds before the stop.
  NavdProcess navd(cfg, path, dir.file("stderr"), {{"WATCHDOG_USEC", "10000"}});
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  ASSERT_TRUE(navd.running()) << navd.log();
  const double stop_s = navd.stop(SIGTERM);
  EXPECT_TRUE(navd.exited_cleanly()) << navd.wait_status() << navd.log();
  EXPECT_LT(stop_s, 1.0) << navd.log();
  close(fd);
}

}  // namespace
}  // namespace navd::test

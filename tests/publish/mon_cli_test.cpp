// `navtool mon` as a user runs it, listening on loopback while the test
// sends it navd's datagrams: --json, the summary lines when stdout is not a
// terminal, and the in-place screen in a real terminal (a tmux pane).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/support/process.h"
#include "daemon/udp_publisher.h"
#include "publish_fixture.h"
#include "runtime/status_report.h"
#include "udp_socket.h"

namespace navd {
namespace {

using testing::HasSubstr;

// A port nobody listens on now: the kernel's choice, released.
int free_port() {
  test::LoopbackReceiver r;
  return r.port();
}

// Sends a NAV and a STATUS datagram to 127.0.0.1:port every 20 ms through
// navd's own publisher, until destroyed.
class Sender {
 public:
  explicit Sender(int port) {
    UdpOutputConfig c;
    c.nav.destinations = c.status.destinations = {"127.0.0.1:" + std::to_string(port)};
    c.nmea.destinations.clear();
    pub_ = std::make_unique<daemon::UdpPublisher>(c);
    thread_ = std::thread([this] {
      char nav[1024];
      static char st[8192];
      runtime::StatusReport r;
      r.mode = NavStatus::Aided;
      r.sensors[0] = {"imu", 200.0, 0.004, 0, false, 0, runtime::kUnknown};
      r.n_sensors = 1;
      while (!stop_) {
        const std::size_t n =
            runtime::encode_nav(test::known_solution(), test::known_time(), "navd", nav, sizeof nav);
        pub_->send(daemon::UdpStream::Nav, nav, n);
        pub_->send(daemon::UdpStream::Status, st, runtime::encode_status(r, "navd", st, sizeof st));
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    });
  }
  ~Sender() {
    stop_ = true;
    thread_.join();
  }

 private:
  std::unique_ptr<daemon::UdpPublisher> pub_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

std::string navtool_path() { return std::string(NAVD_BINARY_DIR) + "/tools/navtool"; }

// `navtool mon` on 127.0.0.1:port with more arguments, stdout and stderr.
test::CommandResult mon(int port, const std::string& args) {
  return test::run_command(navtool_path() + " mon --listen 127.0.0.1:" + std::to_string(port) + " " +
                           args + " 2>&1");
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

TEST(NavtoolMon, JsonPrintsTheRawDatagramsAndStopsAfterCount) {
  const int port = free_port();
  const Sender sender(port);
  const auto r = mon(port, "--json --count 4 --timeout 20");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> l = lines_of(r.output);
  ASSERT_EQ(l.size(), 4u) << r.output;
  for (const std::string& x : l) {
    const nlohmann::json j = nlohmann::json::parse(x);
    EXPECT_TRUE(j["class"] == "NAV" || j["class"] == "STATUS") << x;
    EXPECT_EQ(j["navd_schema"], runtime::kNavdSchema);
  }
}

TEST(NavtoolMon, WithoutATerminalItPrintsOneSummaryLinePerInterval) {
  const int port = free_port();
  const Sender sender(port);
  const auto r = mon(port, "--timeout 2.5 --interval 0.5");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos) << "no terminal escapes into a pipe";
  const std::vector<std::string> l = lines_of(r.output);
  EXPECT_GE(l.size(), 3u) << r.output;
  EXPECT_LE(l.size(), 6u) << r.output;
  for (const std::string& x : l) {
    EXPECT_THAT(x, HasSubstr("2026-12-17T06:30:15.250Z aided lat 48.1371540 lon -11.5753820"));
    EXPECT_THAT(x, HasSubstr("| imu 200.0Hz"));
  }
}

TEST(NavtoolMon, NoDatagramIsAnErrorNamingTheAddress) {
  const int port = free_port();
  const auto r = mon(port, "--timeout 0.3");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.output, HasSubstr("no datagram arrived 127.0.0.1:" + std::to_string(port)));
}

TEST(NavtoolMon, BadListenAddressIsAnError) {
  const auto r = test::run_command(navtool_path() + " mon --listen localhost:10111 --timeout 0.1 2>&1");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.output, HasSubstr("\"localhost\" is not an IPv4 address"));
}

// A tmux server of this test's own (its own socket name), killed at the end.
class TmuxPane {
 public:
  TmuxPane(const std::string& command, int width, int height)
      : server_("navd-mon-test-" + std::to_string(getpid())) {
    const auto r = tmux("new-session -d -s mon -x " + std::to_string(width) + " -y " +
                        std::to_string(height) + " '" + command + "'");
    EXPECT_EQ(r.status, 0) << r.output;
  }
  ~TmuxPane() { tmux("kill-server"); }
  std::string capture() { return tmux("capture-pane -p -t mon").output; }

 private:
  test::CommandResult tmux(const std::string& args) {
    return test::run_command("tmux -L " + server_ + " -f /dev/null " + args + " 2>&1");
  }
  std::string server_;
};

int count_of(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

// "NAV 123" of the header line.
long nav_count(const std::string& screen) {
  const std::size_t p = screen.find("NAV ");
  return p == std::string::npos ? -1 : std::stol(screen.substr(p + 4));
}

TEST(NavtoolMon, InATerminalTheScreenIsRefreshedInPlace) {
  const int port = free_port();
  const Sender sender(port);
  TmuxPane pane(navtool_path() + " mon --listen 127.0.0.1:" + std::to_string(port) + " --timeout 30",
                100, 40);
  std::string first;
  for (int i = 0; i < 100 && nav_count(first) < 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    first = pane.capture();
  }
  ASSERT_GE(nav_count(first), 1) << first;
  std::string later = first;
  for (int i = 0; i < 100 && nav_count(later) <= nav_count(first); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    later = pane.capture();
  }
  EXPECT_GT(nav_count(later), nav_count(first)) << later;
  // In place: one header, one position block, at the top of the pane.
  EXPECT_EQ(later.rfind("navtool mon: navd", 0), 0u) << later;
  EXPECT_EQ(count_of(later, "navtool mon:"), 1) << later;
  EXPECT_EQ(count_of(later, "Latitude"), 1) << later;
  EXPECT_THAT(later, HasSubstr("aided"));
  EXPECT_THAT(later, HasSubstr("48.137154000"));
  EXPECT_THAT(later, HasSubstr("Heading"));
  EXPECT_THAT(later, testing::ContainsRegex("imu +200.0"));
}

}  // namespace
}  // namespace navd

// navd live as systemd runs it, with a NOTIFY_SOCKET of the test's own: with
// every device missing (a serial port that is not there, a Modbus server that
// does not answer) it still starts, says READY=1, reports each device once
// and keeps retrying; SIGTERM stops it with exit 0 within 1 s and STOPPING=1.
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <thread>

#include "tests/support/file_bytes.h"
#include "tests/support/temp_dir.h"
#include "tests/support/van_drive.h"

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

class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : path_(path) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    path.copy(a.sun_path, sizeof a.sun_path - 1);
    if (bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) throw std::runtime_error("bind " + path);
    timeval tv{0, 200000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~NotifySocket() { close(fd_); }
  /// Collects datagrams until one contains `what` or `seconds` pass.
  bool wait_for(const std::string& what, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    char buf[4096];
    while (std::chrono::steady_clock::now() < end) {
      const ssize_t n = recv(fd_, buf, sizeof buf, 0);
      if (n > 0) got_.append(buf, static_cast<std::size_t>(n)).push_back('\n');
      if (got_.find(what) != std::string::npos) return true;
    }
    return false;
  }
  const std::string& got() const { return got_; }

 private:
  std::string path_, got_;
  int fd_ = -1;
};

TEST(NavdLive, MissingDevicesAreReportedAndRetriedAndSigtermStopsItCleanly) {
  TempDir dir;
  const std::string cfg = missing_devices_config(dir);
  NotifySocket notify(dir.file("notify"));
  const std::string err = dir.file("stderr");
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("NOTIFY_SOCKET", dir.file("notify").c_str(), 1);
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    const std::string navd = std::string(NAVD_BINARY_DIR) + "/daemon/navd";
    execl(navd.c_str(), navd.c_str(), "--config", cfg.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  EXPECT_TRUE(notify.wait_for("READY=1", 10.0)) << notify.got() << read_file(err);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // a few reopen attempts
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, WNOHANG), 0) << "navd stopped by itself: " << read_file(err);

  const auto t0 = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  const double stop_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << read_file(err);
  EXPECT_LT(stop_s, 1.0);
  EXPECT_TRUE(notify.wait_for("STOPPING=1", 1.0)) << notify.got();

  const std::string log = read_file(err);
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

}  // namespace
}  // namespace navd::test

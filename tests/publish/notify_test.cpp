// sd_notify through libsystemd to a NOTIFY_SOCKET the test owns (systemd is
// not PID 1 here): the datagrams navd's unit relies on arrive as systemd
// reads them.
#include "daemon/notify.h"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace navd::daemon {
namespace {

class NotifySocket : public testing::Test {
 protected:
  void SetUp() override {
    char dir[] = "/tmp/navd_notify_XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    dir_ = dir;
    path_ = dir_ + "/notify";
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    path_.copy(a.sun_path, sizeof a.sun_path - 1);
    ASSERT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    setenv("NOTIFY_SOCKET", path_.c_str(), 1);
    unsetenv("WATCHDOG_USEC");
    unsetenv("WATCHDOG_PID");
  }
  void TearDown() override {
    close(fd_);
    unlink(path_.c_str());
    rmdir(dir_.c_str());
    unsetenv("NOTIFY_SOCKET");
    unsetenv("WATCHDOG_USEC");
    unsetenv("WATCHDOG_PID");
  }
  // The next datagram, "" when none is waiting (sd_notify has returned: a
  // datagram it sent is already queued).
  std::string next() {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, 0) != 1) return "";
    char buf[4096];
    const ssize_t n = recv(fd_, buf, sizeof buf, 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
  }

  std::string dir_, path_;
  int fd_ = -1;
};

TEST_F(NotifySocket, ReadyStatusWatchdogStoppingArriveInOrder) {
  const Notifier n;
  EXPECT_TRUE(n.enabled());
  EXPECT_TRUE(n.ready());
  EXPECT_TRUE(n.status(NavStatus::Coasting, "gps stale"));
  EXPECT_TRUE(n.watchdog());
  EXPECT_TRUE(n.status(NavStatus::Aided, ""));
  EXPECT_TRUE(n.stopping());
  EXPECT_EQ(next(), "READY=1");
  EXPECT_EQ(next(), "STATUS=navigation coasting; gps stale");
  EXPECT_EQ(next(), "WATCHDOG=1");
  EXPECT_EQ(next(), "STATUS=navigation aided");
  EXPECT_EQ(next(), "STOPPING=1");
  EXPECT_EQ(next(), "");
}

TEST_F(NotifySocket, LongStatusIsTruncated) {
  const Notifier n;
  EXPECT_TRUE(n.status(std::string(500, 's').c_str()));
  EXPECT_EQ(next(), "STATUS=" + std::string(200, 's'));
}

TEST_F(NotifySocket, WithoutNotifySocketNothingIsSent) {
  unsetenv("NOTIFY_SOCKET");
  const Notifier n;
  EXPECT_FALSE(n.enabled());
  EXPECT_FALSE(n.ready());
  EXPECT_FALSE(n.watchdog());
  EXPECT_EQ(next(), "");
}

TEST_F(NotifySocket, WatchdogTimeoutComesFromWatchdogUsecForThisProcess) {
  EXPECT_EQ(Notifier().watchdog_timeout_ns(), 0);
  setenv("WATCHDOG_USEC", "3000000", 1);
  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  EXPECT_EQ(Notifier().watchdog_timeout_ns(), 3'000'000'000);
  setenv("WATCHDOG_PID", std::to_string(getpid() + 1).c_str(), 1);
  EXPECT_EQ(Notifier().watchdog_timeout_ns(), 0) << "another process's watchdog";
}

}  // namespace
}  // namespace navd::daemon

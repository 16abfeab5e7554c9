// A NOTIFY_SOCKET of the test's own (systemd is not PID 1 here): a unix
// datagram socket bound to a path, drained by a thread as systemd drains its
// own (sd_notify blocks while the socket's queue is full), collecting what
// navd's sd_notify sends.
#pragma once

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

namespace navd::test {

class NotifySocket {
 public:
  explicit NotifySocket(const std::string& path) : path_(path) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    path.copy(a.sun_path, sizeof a.sun_path - 1);
    if (bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) throw std::runtime_error("bind " + path);
    timeval tv{0, 50000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    thread_ = std::thread([this] {
      char buf[4096];
      while (!stop_) {
        const ssize_t n = recv(fd_, buf, sizeof buf, 0);
        if (n <= 0) continue;
        std::lock_guard<std::mutex> lock(m_);
        got_.append(buf, static_cast<std::size_t>(n)).push_back('\n');
      }
    });
  }
  ~NotifySocket() {
    stop_ = true;
    thread_.join();
    close(fd_);
  }
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;

  const std::string& path() const { return path_; }
  /// Waits until what arrived contains `what`, at most `seconds`.
  bool wait_for(const std::string& what, double seconds) const {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    for (;;) {
      if (got().find(what) != std::string::npos) return true;
      if (std::chrono::steady_clock::now() >= end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  /// How many datagrams that arrived were exactly `what` ("WATCHDOG=1").
  std::size_t count(const std::string& what) const {
    const std::string all = "\n" + got(), line = "\n" + what + "\n";
    std::size_t n = 0;
    for (std::size_t p = 0; (p = all.find(line, p)) != std::string::npos; p += line.size() - 1) ++n;
    return n;
  }
  /// Everything that arrived, a line per datagram.
  std::string got() const {
    std::lock_guard<std::mutex> lock(m_);
    return got_;
  }

 private:
  std::string path_;
  int fd_ = -1;
  mutable std::mutex m_;
  std::string got_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace navd::test

// navd in live mode as systemd starts it, from a test: its own NOTIFY_SOCKET,
// stderr (the journal lines) into a file, optional environment (LD_PRELOAD);
// stopped by a signal with the exit status and how long the exit took.
// The destructor kills a navd that is still running.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "tests/support/file_bytes.h"

namespace navd::test {

class NavdProcess {
 public:
  NavdProcess(const std::string& config, const std::string& notify_socket, std::string stderr_path,
              const std::vector<std::pair<std::string, std::string>>& env = {})
      : stderr_path_(std::move(stderr_path)) {
    pid_ = fork();
    if (pid_ == 0) {
      setenv("NOTIFY_SOCKET", notify_socket.c_str(), 1);
      for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
      const int fd = open(stderr_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 2);
      // As systemd starts it: no descriptor of the test's (a pty the test
      // later closes would otherwise stay open in navd).
      close_range(3, ~0U, 0);
      const std::string navd = std::string(NAVD_BINARY_DIR) + "/daemon/navd";
      execl(navd.c_str(), navd.c_str(), "--config", config.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    if (pid_ < 0) throw std::runtime_error("fork failed");
  }
  ~NavdProcess() {
    if (running()) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  NavdProcess(const NavdProcess&) = delete;
  NavdProcess& operator=(const NavdProcess&) = delete;

  pid_t pid() const { return pid_; }
  bool running() {
    int st = 0;
    if (status_ < 0 && waitpid(pid_, &st, WNOHANG) == pid_) status_ = st;
    return status_ < 0;
  }
  /// Sends `sig` and waits for the exit, at most timeout_s (then SIGKILL).
  /// Returns the seconds from the signal to the exit.
  double stop(int sig = SIGTERM, double timeout_s = 5.0) {
    const auto t0 = std::chrono::steady_clock::now();
    kill(pid_, sig);
    while (running()) {
      if (std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(timeout_s)) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status_, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  /// Exited by itself with exit code 0.
  bool exited_cleanly() const { return status_ >= 0 && WIFEXITED(status_) && WEXITSTATUS(status_) == 0; }
  int wait_status() const { return status_; }
  /// What navd wrote to stderr so far.
  std::string log() const { return read_file(stderr_path_); }

 private:
  std::string stderr_path_;
  pid_t pid_ = -1;
  int status_ = -1;
};

}  // namespace navd::test

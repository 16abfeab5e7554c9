// `navtool replay` run as a child process the test talks to: its stdout
// through a pipe (the endpoints it prints first, the report at the end), its
// exit status, and signals.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

namespace navd::test {

class ReplayProcess {
 public:
  explicit ReplayProcess(const std::vector<std::string>& args) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
    const std::string exe = std::string(NAVD_BINARY_DIR) + "/tools/navtool";
    std::vector<std::string> argv_s{exe, "replay"};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fds[1], STDOUT_FILENO);
      std::vector<char*> argv;
      for (auto& a : argv_s) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(exe.c_str(), argv.data());
      _exit(127);
    }
    ::close(fds[1]);
    out_ = fds[0];
  }
  ~ReplayProcess() {
    if (pid_ > 0 && status_ < 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    ::close(out_);
  }
  ReplayProcess(const ReplayProcess&) = delete;
  ReplayProcess& operator=(const ReplayProcess&) = delete;

  /// The next line of stdout (without the newline); "" once it ended or
  /// after timeout_s without one.
  std::string line(double timeout_s = 10.0) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    for (;;) {
      const auto nl = buf_.find('\n');
      if (nl != std::string::npos) {
        std::string l = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        return l;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          until - std::chrono::steady_clock::now());
      if (left.count() <= 0 || !read_some(static_cast<int>(left.count()))) return "";
    }
  }
  /// The first line starting with `prefix`, skipping others ("" if none came).
  std::string line_starting(const std::string& prefix, double timeout_s = 10.0) {
    for (std::string l = line(timeout_s);; l = line(timeout_s)) {
      if (l.rfind(prefix, 0) == 0 || l.empty()) return l;
    }
  }
  /// Waits up to timeout_s for the exit and returns the exit status
  /// (128 + signal when killed; -1 while it still runs) and all stdout left.
  int wait(double timeout_s, std::string* rest = nullptr) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (status_ < 0 && std::chrono::steady_clock::now() < until) {
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) == pid_) status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      else read_some(20);
    }
    while (status_ >= 0 && read_some(0)) {
    }
    if (rest) *rest = buf_;
    return status_;
  }
  bool running() {
    int st = 0;
    if (status_ < 0 && waitpid(pid_, &st, WNOHANG) == pid_)
      status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return status_ < 0;
  }
  void signal(int sig) const { kill(pid_, sig); }

 private:
  bool read_some(int timeout_ms) {
    pollfd p{out_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return false;
    char b[4096];
    const ssize_t n = ::read(out_, b, sizeof b);
    if (n <= 0) return false;
    buf_.append(b, static_cast<std::size_t>(n));
    return true;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  int status_ = -1;
  std::string buf_;
};

}  // namespace navd::test

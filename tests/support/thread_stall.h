// Stalls one thread of another process, and only that one, as a bug that
// blocks it would: ptrace(2) seizes the thread (found by its name,
// /proc/PID/task/TID/comm) and interrupts it into a ptrace-stop; the other
// threads run on. The destructor (or resume()) detaches, and the thread goes
// on from where it was (a system call it was in returns EINTR or restarts).
// SIGSTOP could not do this: it stops every thread of the process.
#pragma once

#include <dirent.h>
#include <sys/ptrace.h>
#include <sys/types.h>
#include <sys/wait.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace navd::test {

/// The thread of `pid` named `name` (pthread_setname_np), -1 when none is.
inline pid_t thread_named(pid_t pid, const std::string& name) {
  const std::string dir = "/proc/" + std::to_string(pid) + "/task";
  DIR* d = opendir(dir.c_str());
  if (!d) return -1;
  pid_t found = -1;
  while (const dirent* e = readdir(d)) {
    std::string comm;
    std::getline(std::ifstream(dir + "/" + e->d_name + "/comm"), comm);
    if (comm == name) found = static_cast<pid_t>(std::stol(e->d_name));
  }
  closedir(d);
  return found;
}

class ThreadStall {
 public:
  /// Stops thread `tid` of a child process of the caller's; the calling
  /// thread must also be the one that resumes it. Throws when ptrace refuses.
  explicit ThreadStall(pid_t tid) : tid_(tid) {
    if (ptrace(PTRACE_SEIZE, tid_, nullptr, nullptr) != 0) throw std::runtime_error("PTRACE_SEIZE failed");
    int st = 0;
    if (ptrace(PTRACE_INTERRUPT, tid_, nullptr, nullptr) != 0 || waitpid(tid_, &st, __WALL) != tid_) {
      ptrace(PTRACE_DETACH, tid_, nullptr, nullptr);
      throw std::runtime_error("PTRACE_INTERRUPT failed");
    }
  }
  ~ThreadStall() { resume(); }
  ThreadStall(const ThreadStall&) = delete;
  ThreadStall& operator=(const ThreadStall&) = delete;

  void resume() {
    if (tid_ > 0) ptrace(PTRACE_DETACH, tid_, nullptr, nullptr);
    tid_ = -1;
  }

 private:
  pid_t tid_;
};

}  // namespace navd::test

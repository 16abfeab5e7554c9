#include "daemon/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

#include "daemon/log.h"

namespace navd::daemon {
namespace {

void refused(const std::string& name, const std::string& what, int err) {
  log(Priority::Warning, name + ": " + what + " refused (" + std::strerror(err) + "); going on without it");
}

std::string cpu_list(const std::vector<int>& cpus) {
  std::string s;
  for (const int c : cpus) s += (s.empty() ? "" : ",") + std::to_string(c);
  return s;
}

}  // namespace

int apply_thread_settings(pthread_t thread, const std::string& name, const ThreadSettings& s) {
  int refusals = 0;
  pthread_setname_np(thread, name.substr(0, 15).c_str());
  if (s.priority > 0) {
    sched_param p{};
    p.sched_priority = s.priority;
    if (const int e = pthread_setschedparam(thread, SCHED_FIFO, &p); e != 0) {
      refused(name, "SCHED_FIFO priority " + std::to_string(s.priority), e);
      ++refusals;
    }
  }
  if (!s.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    bool representable = true;
    for (const int c : s.cpus) {
      if (c < CPU_SETSIZE) CPU_SET(c, &set);
      else representable = false;
    }
    const int e = representable ? pthread_setaffinity_np(thread, sizeof set, &set) : EINVAL;
    if (e != 0) {
      refused(name, "CPU affinity [" + cpu_list(s.cpus) + "]", e);
      ++refusals;
    }
  }
  return refusals;
}

bool lock_memory(bool wanted) {
  if (!wanted) return true;
  // Locked, a thread's stack is resident in full: glibc's default of
  // RLIMIT_STACK (8 MiB) would add 8 MiB of RAM per thread.
  pthread_attr_t attr;
  if (pthread_attr_init(&attr) == 0) {
    if (pthread_attr_setstacksize(&attr, kLockedThreadStack_bytes) == 0) pthread_setattr_default_np(&attr);
    pthread_attr_destroy(&attr);
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return true;
  refused("navd", "mlockall", errno);
  return false;
}

}  // namespace navd::daemon

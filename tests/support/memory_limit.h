// Runs a function in a child process whose address space is capped
// (RLIMIT_AS) at what the parent maps now plus `extra_bytes`: a reader that
// allocates beyond the cap gets std::bad_alloc (or dies) there instead of
// passing. The child's exit status is the function's result (0: pass).
// AddressSanitizer maps terabytes of shadow memory, so a sanitizer build
// cannot cap the address space: callers skip the test there and say so.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstddef>
#include <fstream>
#include <functional>
#include <string>

namespace navd::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kCanCapAddressSpace = false;
#else
inline constexpr bool kCanCapAddressSpace = true;
#endif

/// The parent's mapped size (VmSize of /proc/self/status), bytes.
inline std::size_t mapped_bytes() {
  std::ifstream in("/proc/self/status");
  std::string key;
  std::size_t kib = 0;
  while (in >> key) {
    if (key == "VmSize:") {
      in >> kib;
      break;
    }
    in.ignore(1 << 16, '\n');
  }
  return kib * 1024;
}

/// The exit status of fn() run under the cap; 128 + signal when it died.
inline int run_capped(std::size_t extra_bytes, const std::function<int()>& fn) {
  const std::size_t cap = mapped_bytes() + extra_bytes;
  const pid_t pid = fork();
  if (pid == 0) {
    const rlimit lim{cap, cap};
    if (setrlimit(RLIMIT_AS, &lim) != 0) _exit(100);
    int rc = 101;
    try {
      rc = fn();
    } catch (...) {
      rc = 102;  // std::bad_alloc or anything fn() did not expect
    }
    _exit(rc);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace navd::test

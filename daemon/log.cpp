#include "daemon/log.h"

#include <atomic>
#include <cstdio>

namespace navd::daemon {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::Info)};
}  // namespace

void set_log_level(LogLevel level) { g_level.store(static_cast<int>(level), std::memory_order_relaxed); }

void log(Priority p, const std::string& message) {
  if (static_cast<int>(p) > g_level.load(std::memory_order_relaxed)) return;
  // One fprintf per line: lines from several threads do not interleave.
  std::fprintf(stderr, "<%d>navd: %s\n", static_cast<int>(p), message.c_str());
}

}  // namespace navd::daemon

#include "daemon/log.h"

#include <cstdio>

namespace navd::daemon {

void log(Priority p, const std::string& message) {
  // One fprintf per line: lines from several threads do not interleave.
  std::fprintf(stderr, "<%d>navd: %s\n", static_cast<int>(p), message.c_str());
}

}  // namespace navd::daemon

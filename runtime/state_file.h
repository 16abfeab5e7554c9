// The warm-start state file ([state] file, docs/daemon.md): the estimated
// sensor errors and their covariance (filter/sensor_errors.h) of the last
// run, saved at stop and every save_interval_s, read at the next start. A
// text file, one state per line with its solution.csv name, so that a file
// saved with other states (a changed [states] section) is recognised and
// ignored rather than misread:
//
//   navd-state 1
//   states N
//   <name> <value>                      N lines, layout order
//   <P(i,0)> ... <P(i,N-1)>             N lines
//   end
#pragma once

#include <optional>
#include <string>

#include "filter/sensor_errors.h"

namespace navd::runtime {

/// Writes e (taken with layout L) to `path` atomically: a temporary file
/// beside it, then rename(2), so that a crash leaves the old file or the new
/// one, never half of one. Throws std::runtime_error naming the file.
void save_state_file(const std::string& path, const SensorErrors& e, const StateLayout& L);

struct StateFileLoad {
  std::optional<SensorErrors> errors;  // with P multiplied by the inflation
  std::string problem;                 // why there are none: "missing", or what is wrong (with the line)
};

/// Reads `path` for layout L, multiplying the covariance by `inflation`
/// (>= 1: the errors drift between runs). A missing, unreadable or corrupt
/// file, or one of another layout, gives no errors and the problem.
StateFileLoad load_state_file(const std::string& path, const StateLayout& L, double inflation);

}  // namespace navd::runtime

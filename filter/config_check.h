// The one validation of a FilterConfig: what the filter needs of its
// configuration to run. The Navigator throws on the first problem; the config
// loader (config/config_loader.h) maps each problem's key to FILE:LINE of the
// config file, so `navtool config --check` and `navd --check-config` reject
// exactly what the Navigator would.
#pragma once

#include <string>
#include <vector>

#include "filter/filter_config.h"

namespace navd {

/// Longest delay horizon: the sample buffers are sized from it at
/// construction (filter/delay_line.h), and a receiver that needs more than
/// 5 s of latency is broken rather than slow.
constexpr double kMaxDelayHorizon_s = 5.0;

struct ConfigProblem {
  std::string key;     // dotted config-file key, e.g. "imu.rate_hz"
  std::string reason;  // what the user must change
};

/// Every problem of c, in config-file order; empty when the filter can run it.
std::vector<ConfigProblem> validate(const FilterConfig& c);

/// Every key validate() can name, each once (for tests: each must be caught
/// by the loader with its line).
std::vector<std::string> validated_keys();

}  // namespace navd

#include "tools/sim/rough_levels.h"

#include <stdexcept>

#include "config/config_schema.h"

namespace navd::sim {

// The names are the config's ([imu] sample_timing), so that a scenario file,
// `navtool sim --imu-timing` and navd.toml spell them alike.
const char* to_string(SampleTiming t) {
  for (const auto& c : config_detail::kSampleTiming)
    if (c.value == t) return c.name;
  return "instant";
}

SampleTiming parse_sample_timing(const std::string& s) {
  for (const auto& c : config_detail::kSampleTiming)
    if (s == c.name) return c.value;
  throw std::invalid_argument("'" + s + "' is not instant, mean_before or mean_after");
}

}  // namespace navd::sim

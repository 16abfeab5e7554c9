#include "tools/sim/rough_levels.h"

#include <stdexcept>

namespace navd::sim {

const char* to_string(SampleTiming t) {
  switch (t) {
    case SampleTiming::MeanBefore: return "mean_before";
    case SampleTiming::MeanAfter: return "mean_after";
    case SampleTiming::Instant: break;
  }
  return "instant";
}

SampleTiming parse_sample_timing(const std::string& s) {
  if (s == "instant") return SampleTiming::Instant;
  if (s == "mean_before") return SampleTiming::MeanBefore;
  if (s == "mean_after") return SampleTiming::MeanAfter;
  throw std::invalid_argument("'" + s + "' is not instant, mean_before or mean_after");
}

}  // namespace navd::sim

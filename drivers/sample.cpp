#include "drivers/sample.h"

namespace navd::drv {

std::string flag_names(std::uint32_t flags) {
  static constexpr struct {
    std::uint32_t bit;
    const char* name;
  } kNames[] = {{kSaturated, "saturated"}, {kStale, "stale"}, {kInterpolated, "interpolated"}};
  std::string s;
  for (const auto& n : kNames) {
    if (!(flags & n.bit)) continue;
    if (!s.empty()) s += '|';
    s += n.name;
  }
  return s;
}

}  // namespace navd::drv

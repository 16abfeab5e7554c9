#include "tools/replay/pacing.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace navd::replay {

Pacer::Pacer(double speed, std::int64_t t_first_ns, std::int64_t start_ns)
    : speed_(speed), t_first_ns_(t_first_ns), start_ns_(start_ns) {
  if (!(speed > 0.0) || !std::isfinite(speed))
    throw std::invalid_argument("replay speed must be a positive factor (1: the recorded pace)");
}

std::int64_t Pacer::deadline_ns(std::int64_t t_rec_ns) const {
  return start_ns_ + std::llround(static_cast<double>(t_rec_ns - t_first_ns_) / speed_);
}

PacingFigures PacingLog::figures() const {
  PacingFigures f;
  f.count = late_ns_.size();
  if (late_ns_.empty()) return f;
  std::vector<std::int64_t> v = late_ns_;
  const auto rank = [&](double p) {
    const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    const std::size_t i = std::min(v.size() - 1, k == 0 ? 0 : k - 1);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
    return v[i];
  };
  f.p50_ns = rank(0.50);
  f.p99_ns = rank(0.99);
  f.max_ns = *std::max_element(v.begin(), v.end());
  return f;
}

}  // namespace navd::replay

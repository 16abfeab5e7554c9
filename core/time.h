// Time on navd's one monotonic time base: integer nanoseconds, so that equal
// inputs give bit-equal runs; seconds (double) only at the edges.
#pragma once

#include <cstdint>

namespace navd {

constexpr std::int64_t kNsPerS = 1'000'000'000;

inline double ns_to_s(std::int64_t t_ns) { return 1e-9 * static_cast<double>(t_ns); }
/// Rounds to the nearest nanosecond.
inline std::int64_t s_to_ns(double t_s) { return static_cast<std::int64_t>(t_s * 1e9 + (t_s >= 0 ? 0.5 : -0.5)); }

}  // namespace navd

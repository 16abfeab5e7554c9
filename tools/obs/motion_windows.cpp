#include "tools/obs/motion_windows.h"

#include <algorithm>
#include <cmath>

#include "core/time.h"

namespace navd::obs {

const char* motion_name(Motion m) {
  switch (m) {
    case Motion::Static: return "static";
    case Motion::Straight: return "straight";
    case Motion::Turning: return "turning";
    case Motion::Manoeuvre: return "manoeuvre";
  }
  return "?";
}

Motion classify_motion(const std::vector<ImuSample>& imu, std::int64_t t0_ns, std::int64_t t1_ns, double speed_mps,
                       const MotionThresholds& th) {
  const auto first = std::lower_bound(imu.begin(), imu.end(), t0_ns,
                                      [](const ImuSample& s, std::int64_t t) { return s.t_ns < t; });
  double sum_wz = 0.0, sum_wxy2 = 0.0, sum_df = 0.0;
  int n = 0;
  for (auto it = first; it != imu.end() && it->t_ns <= t1_ns; ++it) {
    if (it == imu.begin()) continue;
    // Increments become rates over their own interval.
    const double dt = ns_to_s(it->t_ns - std::prev(it)->t_ns);
    if (!(dt > 0.0)) continue;
    const double k = it->increments ? 1.0 / dt : 1.0;
    const Eigen::Vector3d w = k * it->w_ib_b_radps, f = k * it->f_b_mps2;
    sum_wz += w.z();
    sum_wxy2 += w.head<2>().squaredNorm();
    sum_df += f.norm() - kG0_mps2;
    ++n;
  }
  if (n == 0) return Motion::Static;
  if (std::sqrt(sum_wxy2 / n) > th.tilt_rate_radps || std::abs(sum_df / n) > th.specific_force_mps2) return Motion::Manoeuvre;
  if (std::abs(sum_wz / n) > th.turn_rate_radps) return Motion::Turning;
  return speed_mps < th.static_speed_mps ? Motion::Static : Motion::Straight;
}

std::vector<MotionWindow> merge_motion(const std::vector<Motion>& per_chunk) {
  std::vector<MotionWindow> w;
  for (std::size_t i = 0; i < per_chunk.size(); ++i) {
    if (w.empty() || w.back().motion != per_chunk[i]) w.push_back({i, i, per_chunk[i]});
    w.back().end = i + 1;
  }
  return w;
}

}  // namespace navd::obs

#include "runtime/time_offset.h"

#include <algorithm>
#include <cmath>

#include "core/time.h"

namespace navd::runtime {
namespace {

constexpr int kMinFixes = 20;
constexpr double kMinCorrelation = 0.5;
constexpr double kVerticalWindow_s = 1.0;

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

// Prefix sums of the yaw rate about the vertical (rad), over the IMU times,
// so that the mean over any interval is two look-ups.
struct YawRate {
  std::vector<double> t_s, cum;  // cum[i]: integral up to t_s[i]

  double integral(double t) const {
    if (t <= t_s.front()) return cum.front();
    if (t >= t_s.back()) return cum.back();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), t) - t_s.begin());
    const double u = (t - t_s[i - 1]) / (t_s[i] - t_s[i - 1]);
    return cum[i - 1] + u * (cum[i] - cum[i - 1]);
  }
  double mean(double a, double b) const { return (integral(b) - integral(a)) / (b - a); }
};

YawRate yaw_rate(const std::vector<ImuSample>& imu) {
  YawRate y;
  const std::size_t n = imu.size();
  y.t_s.resize(n);
  y.cum.assign(n, 0.0);
  std::vector<Eigen::Vector3d> cum_f(n + 1, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    y.t_s[i] = ns_to_s(imu[i].t_ns);
    const double dt = i ? y.t_s[i] - y.t_s[i - 1] : 0.0;
    // Rates and increments alike: only directions and ratios matter here.
    const Eigen::Vector3d f = imu[i].increments && dt > 0 ? Eigen::Vector3d(imu[i].f_b_mps2 / dt) : imu[i].f_b_mps2;
    cum_f[i + 1] = cum_f[i] + f;
  }
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 1; i < n; ++i) {
    while (y.t_s[lo] < y.t_s[i] - 0.5 * kVerticalWindow_s) ++lo;
    while (hi + 1 < n && y.t_s[hi + 1] <= y.t_s[i] + 0.5 * kVerticalWindow_s) ++hi;
    const Eigen::Vector3d f = cum_f[hi + 1] - cum_f[lo];
    const Eigen::Vector3d down = -f.normalized();  // specific force points up
    const double dt = y.t_s[i] - y.t_s[i - 1];
    // An increment covers (t_{i-1}, t_i]; rates at the two ends are averaged
    // (a rectangle would shift the integral by half a sample).
    const double w = imu[i].increments ? imu[i].w_ib_b_radps.dot(down) / dt
                                       : 0.5 * (imu[i - 1].w_ib_b_radps + imu[i].w_ib_b_radps).dot(down);
    y.cum[i] = y.cum[i - 1] + w * dt;
  }
  return y;
}

}  // namespace

TimeOffsetEstimate estimate_time_offset(const std::vector<ImuSample>& imu, const std::vector<GpsSample>& gps,
                                        double max_offset_s, double min_speed_mps) {
  TimeOffsetEstimate e;
  if (imu.size() < 2 || gps.size() < 2) return e;
  const YawRate y = yaw_rate(imu);
  // Course rates (rad/s, about down: east of north positive) between
  // consecutive moving fixes with velocity.
  struct Rate {
    double a_s, b_s, rate;
  };
  std::vector<Rate> course;
  for (std::size_t i = 1; i < gps.size(); ++i) {
    const GpsSample &p = gps[i - 1], &g = gps[i];
    if (!p.has_velocity || !g.has_velocity || p.v_n_mps.head<2>().norm() < min_speed_mps ||
        g.v_n_mps.head<2>().norm() < min_speed_mps)
      continue;
    const double a = ns_to_s(p.t_ns), b = ns_to_s(g.t_ns);
    if (b - a > 1.5) continue;
    const double dchi = wrap(std::atan2(g.v_n_mps.y(), g.v_n_mps.x()) - std::atan2(p.v_n_mps.y(), p.v_n_mps.x()));
    course.push_back({a, b, dchi / (b - a)});
  }
  e.fixes = static_cast<int>(course.size());
  if (e.fixes < kMinFixes) return e;
  const int steps = static_cast<int>(std::lround(max_offset_s * 1000.0));
  std::vector<double> rho(2 * steps + 1, -1.0);
  for (int k = -steps; k <= steps; ++k) {
    const double tau = 1e-3 * k;
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int n = 0;
    for (const Rate& c : course) {
      if (c.a_s + tau < y.t_s.front() || c.b_s + tau > y.t_s.back()) continue;
      const double x = y.mean(c.a_s + tau, c.b_s + tau), z = c.rate;
      sx += x, sy += z, sxx += x * x, syy += z * z, sxy += x * z;
      ++n;
    }
    if (n < kMinFixes) continue;
    const double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    if (vx > 0 && vy > 0) rho[k + steps] = cov / std::sqrt(vx * vy);
  }
  const int best = static_cast<int>(std::max_element(rho.begin(), rho.end()) - rho.begin());
  e.correlation = rho[best];
  if (e.correlation < kMinCorrelation || best == 0 || best == 2 * steps) return e;
  // A parabola through the peak and its neighbours refines it below the 1 ms
  // step; its curvature gives the sigma of a time-delay estimate,
  // var = (1 - rho^2) / (N rho |rho''|) (Carter, "Coherence and time delay
  // estimation", Proc. IEEE 75(2), 1987, in its large-N form).
  const double r0 = rho[best - 1], r1 = rho[best], r2 = rho[best + 1];
  const double curv = (r0 - 2 * r1 + r2) / 1e-6;  // per s^2
  const double shift = 0.5 * (r0 - r2) / (r0 - 2 * r1 + r2);
  e.offset_s = 1e-3 * (best - steps + shift);
  e.sigma_s = curv < 0 ? std::sqrt((1 - r1 * r1) / (e.fixes * r1 * -curv)) : max_offset_s;
  e.found = true;
  return e;
}

}  // namespace navd::runtime

#include "runtime/time_offset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/time.h"

namespace navd::runtime {
namespace {

constexpr int kMinFixes = 20;
constexpr double kMinCorrelation = 0.5;
constexpr double kVerticalWindow_s = 1.0;
// Carter's formula takes the rates' errors as independent; consecutive
// rates share a fix, and a receiver's velocity is smoothed over several
// fixes, so it is optimistic: on 20 rough simulated car drives the speed
// channel's errors were 1.5 times its sigma (RMS).
constexpr double kSigmaFactor = 2.0;

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

// Prefix sums of an IMU signal over the IMU times, so that the mean over any
// interval is two look-ups.
struct Integral {
  std::vector<double> t_s, cum;  // cum[i]: integral up to t_s[i]

  double at(double t) const {
    if (t <= t_s.front()) return cum.front();
    if (t >= t_s.back()) return cum.back();
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), t) - t_s.begin());
    const double u = (t - t_s[i - 1]) / (t_s[i] - t_s[i - 1]);
    return cum[i - 1] + u * (cum[i] - cum[i - 1]);
  }
  double mean(double a, double b) const { return (at(b) - at(a)) / (b - a); }
};

// The specific force of sample i as a rate (increments divided by their
// interval; only directions and ratios matter here).
Eigen::Vector3d force(const std::vector<ImuSample>& imu, std::size_t i, double dt) {
  return imu[i].increments && dt > 0 ? Eigen::Vector3d(imu[i].f_b_mps2 / dt) : imu[i].f_b_mps2;
}

// The integrals of the rate about the vertical (rad) and of the specific
// force along forward_b (m/s).
void integrals(const std::vector<ImuSample>& imu, const Eigen::Vector3d& forward_b, Integral& yaw, Integral& fwd) {
  const std::size_t n = imu.size();
  yaw.t_s.resize(n);
  yaw.cum.assign(n, 0.0);
  fwd.cum.assign(n, 0.0);
  std::vector<Eigen::Vector3d> cum_f(n + 1, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    yaw.t_s[i] = ns_to_s(imu[i].t_ns);
    cum_f[i + 1] = cum_f[i] + force(imu, i, i ? yaw.t_s[i] - yaw.t_s[i - 1] : 0.0);
  }
  fwd.t_s = yaw.t_s;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 1; i < n; ++i) {
    while (yaw.t_s[lo] < yaw.t_s[i] - 0.5 * kVerticalWindow_s) ++lo;
    while (hi + 1 < n && yaw.t_s[hi + 1] <= yaw.t_s[i] + 0.5 * kVerticalWindow_s) ++hi;
    const Eigen::Vector3d down = -(cum_f[hi + 1] - cum_f[lo]).normalized();  // specific force points up
    const double dt = yaw.t_s[i] - yaw.t_s[i - 1];
    // An increment covers (t_{i-1}, t_i]; rates at the two ends are averaged
    // (a rectangle would shift the integral by half a sample).
    const double w = imu[i].increments ? imu[i].w_ib_b_radps.dot(down) / dt
                                       : 0.5 * (imu[i - 1].w_ib_b_radps + imu[i].w_ib_b_radps).dot(down);
    yaw.cum[i] = yaw.cum[i - 1] + w * dt;
    const double f = imu[i].increments ? force(imu, i, dt).dot(forward_b)
                                       : 0.5 * (imu[i - 1].f_b_mps2 + imu[i].f_b_mps2).dot(forward_b);
    fwd.cum[i] = fwd.cum[i - 1] + f * dt;
  }
}

// A GNSS rate over the interval between two consecutive fixes.
struct Rate {
  double a_s, b_s, rate;
};

// The offset tau in [-max_offset_s, max_offset_s] (1 ms steps) that best
// correlates the GNSS rates with the IMU signal's means over the intervals
// shifted by tau.
TimeOffsetChannel search(const Integral& imu, const std::vector<Rate>& gnss, double max_offset_s) {
  TimeOffsetChannel e;
  e.fixes = static_cast<int>(gnss.size());
  if (e.fixes < kMinFixes) return e;
  const int steps = static_cast<int>(std::lround(max_offset_s * 1000.0));
  std::vector<double> rho(2 * steps + 1, -1.0);
  for (int k = -steps; k <= steps; ++k) {
    const double tau = 1e-3 * k;
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int n = 0;
    for (const Rate& c : gnss) {
      if (c.a_s + tau < imu.t_s.front() || c.b_s + tau > imu.t_s.back()) continue;
      const double x = imu.mean(c.a_s + tau, c.b_s + tau), z = c.rate;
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
  e.sigma_s = curv < 0 ? kSigmaFactor * std::sqrt((1 - r1 * r1) / (e.fixes * r1 * -curv)) : max_offset_s;
  e.found = true;
  return e;
}

}  // namespace

TimeOffsetEstimate estimate_time_offset(const std::vector<ImuSample>& imu, const std::vector<GpsSample>& gps,
                                        const Eigen::Vector3d& forward_b, double max_offset_s,
                                        double min_speed_mps) {
  TimeOffsetEstimate e;
  if (imu.size() < 2 || gps.size() < 2) return e;
  Integral yaw, fwd;
  integrals(imu, forward_b.normalized(), yaw, fwd);
  // Between consecutive moving fixes with velocity: the course rate (rad/s,
  // about down: east of north positive) and the rate of the horizontal speed.
  std::vector<Rate> course, speed;
  for (std::size_t i = 1; i < gps.size(); ++i) {
    const GpsSample &p = gps[i - 1], &g = gps[i];
    if (!p.has_velocity || !g.has_velocity) continue;
    const double sp = p.v_n_mps.head<2>().norm(), sg = g.v_n_mps.head<2>().norm();
    const double a = ns_to_s(p.t_ns), b = ns_to_s(g.t_ns);
    if (sp < min_speed_mps || sg < min_speed_mps || b - a > 1.5) continue;
    const double dchi = wrap(std::atan2(g.v_n_mps.y(), g.v_n_mps.x()) - std::atan2(p.v_n_mps.y(), p.v_n_mps.x()));
    course.push_back({a, b, dchi / (b - a)});
    speed.push_back({a, b, (sg - sp) / (b - a)});
  }
  e.course = search(yaw, course, max_offset_s);
  e.speed = search(fwd, speed, max_offset_s);
  // The speed's channel first: a lever arm ahead of the IMU, or the
  // sideslip of a turn, makes the course lead the heading by l/v + k v
  // (0.1 s at 5 m/s), which no offset explains; neither changes the speed.
  const TimeOffsetChannel& use = e.speed.found ? e.speed : e.course;
  e.found = use.found;
  e.offset_s = use.offset_s;
  e.sigma_s = use.sigma_s;
  e.from_speed = e.speed.found;
  return e;
}

std::string start_time_offset_from_recording(NavdConfig& cfg, const RunInputs& in) {
  if (!cfg.filter.states.gps_time_offset || !cfg.reprocess.time_offset_search) return {};
  // The vehicle's forward axis in IMU axes: C_b_v's first row.
  const TimeOffsetEstimate e = estimate_time_offset(in.imu, in.gps, cfg.filter.imu.C_b_v.row(0).transpose());
  std::string out;
  char line[200];
  for (const auto& [name, c] : {std::pair{"speed", &e.speed}, std::pair{"course", &e.course}}) {
    if (c->found)
      std::snprintf(line, sizeof line, "time offset from the %s: %.4f s, sigma %.4f s (correlation %.2f, %d rates)\n",
                    name, c->offset_s, c->sigma_s, c->correlation, c->fixes);
    else  // below the correlation needed, or at the edge of the search
      std::snprintf(line, sizeof line, "time offset from the %s: not found (best correlation %.2f, %d rates)\n", name,
                    c->correlation, c->fixes);
    out += line;
  }
  if (e.found) {
    std::snprintf(line, sizeof line, "gps.time_offset_s: %.4f s from the %s, the time-offset state's start\n",
                  e.offset_s, e.from_speed ? "speed" : "course");
    cfg.filter.gps.time_offset_s = e.offset_s;
    // Found independently of the lever arm, it tells the state apart from
    // the lever arm's along-track part (l_x = v dt at one speed).
    if (e.sigma_s < cfg.filter.gps.time_offset_sigma_s) {
      std::snprintf(line, sizeof line, "%sgps.time_offset_sigma_s: %.4f s, the search's\n", std::string(line).c_str(),
                    e.sigma_s);
      cfg.filter.gps.time_offset_sigma_s = e.sigma_s;
    }
  } else {
    std::snprintf(line, sizeof line, "gps.time_offset_s: not found in the recording, stays %.4f s\n",
                  cfg.filter.gps.time_offset_s);
  }
  return out + line;
}

}  // namespace navd::runtime

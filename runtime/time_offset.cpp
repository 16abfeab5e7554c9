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
// Without the time-offset state, the offset found replaces the configured
// one only when this many sigma away (on navd's own van drives, whose offset
// is 0, the speed's channel finds 1.7 to 3.5 ms with sigmas of 7 to 8 ms).
constexpr double kSignificant = 3.0;
// The search's step, and the grid its IMU integral is sampled on.
constexpr double kGrid_s = 1e-3;
// Steps either side of the peak that its parabola is fitted over.
constexpr int kFitHalfWidth = 20;

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

// The integrals of two IMU signals over the IMU times (piecewise linear
// between them), so that a mean over any interval is two look-ups: the rate
// about the vertical (rad) and the specific force along forward_b (m/s).
struct Integrals {
  std::vector<double> t_s, yaw, fwd;  // yaw[i], fwd[i]: integrals up to t_s[i]
};

// The specific force of sample i as a rate (increments divided by their
// interval; only directions and ratios matter here).
Eigen::Vector3d force(const std::vector<ImuSample>& imu, std::size_t i, double dt) {
  return imu[i].increments && dt > 0 ? Eigen::Vector3d(imu[i].f_b_mps2 / dt) : imu[i].f_b_mps2;
}

Integrals integrals(const std::vector<ImuSample>& imu, const Eigen::Vector3d& forward_b) {
  const std::size_t n = imu.size();
  Integrals in;
  std::vector<double>& t_s = in.t_s;
  t_s.resize(n);
  in.yaw.assign(n, 0.0);
  in.fwd.assign(n, 0.0);
  std::vector<Eigen::Vector3d> cum_f(n + 1, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    t_s[i] = ns_to_s(imu[i].t_ns);
    cum_f[i + 1] = cum_f[i] + force(imu, i, i ? t_s[i] - t_s[i - 1] : 0.0);
  }
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 1; i < n; ++i) {
    while (t_s[lo] < t_s[i] - 0.5 * kVerticalWindow_s) ++lo;
    while (hi + 1 < n && t_s[hi + 1] <= t_s[i] + 0.5 * kVerticalWindow_s) ++hi;
    const Eigen::Vector3d down = -(cum_f[hi + 1] - cum_f[lo]).normalized();  // specific force points up
    const double dt = t_s[i] - t_s[i - 1];
    // An increment covers (t_{i-1}, t_i]; rates at the two ends are averaged
    // (a rectangle would shift the integral by half a sample).
    const double w = imu[i].increments ? imu[i].w_ib_b_radps.dot(down) / dt
                                       : 0.5 * (imu[i - 1].w_ib_b_radps + imu[i].w_ib_b_radps).dot(down);
    in.yaw[i] = in.yaw[i - 1] + w * dt;
    const double f = imu[i].increments ? force(imu, i, dt).dot(forward_b)
                                       : 0.5 * (imu[i - 1].f_b_mps2 + imu[i].f_b_mps2).dot(forward_b);
    in.fwd[i] = in.fwd[i - 1] + f * dt;
  }
  return in;
}

// A GNSS rate over the interval between two consecutive fixes.
struct Rate {
  double a_s, b_s, rate;
};

// The offset tau in [-max_offset_s, max_offset_s] (1 ms steps) that best
// correlates the GNSS rates with the means of the IMU signal whose integral
// over t_s is cum, over the intervals shifted by tau.
TimeOffsetChannel search(const std::vector<double>& t_s, const std::vector<double>& cum,
                         const std::vector<Rate>& gnss, double max_offset_s) {
  TimeOffsetChannel e;
  e.fixes = static_cast<int>(gnss.size());
  if (e.fixes < kMinFixes) return e;
  const int steps = static_cast<int>(std::lround(max_offset_s / kGrid_s));
  // The IMU integral on a 1 ms grid, so that an interval shifted by k ms is
  // its grid position plus k: two interpolations, no search.
  const double t0 = t_s.front();
  const int cells = static_cast<int>((t_s.back() - t0) / kGrid_s);
  std::vector<double> grid(static_cast<std::size_t>(cells) + 1);
  for (std::size_t k = 0, i = 1; k < grid.size(); ++k) {  // i: the first IMU time after the grid's
    const double t = t0 + static_cast<double>(k) * kGrid_s;
    while (i + 1 < t_s.size() && t_s[i] <= t) ++i;
    const double u = std::clamp((t - t_s[i - 1]) / (t_s[i] - t_s[i - 1]), 0.0, 1.0);
    grid[k] = cum[i - 1] + u * (cum[i] - cum[i - 1]);
  }
  struct At {
    int k;
    double u;
  };
  const auto at = [t0](double t) {
    const double p = (t - t0) / kGrid_s;
    const double k = std::floor(p);
    return At{static_cast<int>(k), p - k};
  };
  const auto value = [&grid](At a, int shift) {
    const std::size_t k = static_cast<std::size_t>(a.k + shift);
    return grid[k] + a.u * (grid[k + 1] - grid[k]);
  };
  std::vector<std::pair<At, At>> ends;
  ends.reserve(gnss.size());
  for (const Rate& c : gnss) ends.push_back({at(c.a_s), at(c.b_s)});
  // rho[k + steps] at tau = k ms, evaluated where needed: every 10 ms, then
  // each ms around the best of those (the correlation of signals slower
  // than 10 Hz is smooth at that scale). Unevaluated entries stay -2.
  std::vector<double> rho(2 * steps + 1, -2.0);
  const auto evaluate = [&](int k) {
    double& r = rho[k + steps];
    if (r > -2.0) return;
    r = -1.0;
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    int n = 0;
    for (std::size_t i = 0; i < gnss.size(); ++i) {
      const auto& [a, b] = ends[i];
      if (a.k + k < 0 || b.k + k + 1 > cells) continue;
      const Rate& c = gnss[i];
      const double x = (value(b, k) - value(a, k)) / (c.b_s - c.a_s), z = c.rate;
      sx += x, sy += z, sxx += x * x, syy += z * z, sxy += x * z;
      ++n;
    }
    if (n < kMinFixes) return;
    const double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    if (vx > 0 && vy > 0) r = cov / std::sqrt(vx * vy);
  };
  const auto argmax = [&rho, steps] {
    return static_cast<int>(std::max_element(rho.begin(), rho.end()) - rho.begin()) - steps;
  };
  constexpr int kCoarse = 10;
  for (int k = -steps; k < steps; k += kCoarse) evaluate(k);
  evaluate(steps);
  // Each ms within the fit's reach of the best so far, until the best
  // stays (it moves by at most the fit's half width a pass).
  int best = argmax();
  for (int moved = 1; moved;) {
    for (int k = std::max(-steps, best - kFitHalfWidth); k <= std::min(steps, best + kFitHalfWidth); ++k) evaluate(k);
    const int now = argmax();
    moved = now != best;
    best = now;
  }
  e.correlation = rho[best + steps];
  if (e.correlation < kMinCorrelation || best - kFitHalfWidth < -steps || best + kFitHalfWidth > steps) return e;
  // A least-squares parabola over +-kFitHalfWidth ms about the best step
  // refines the peak and gives its curvature rho'' (the neighbours alone
  // see the kinks that IMU samples crossing the intervals' ends put into
  // rho at the scale of an IMU period: an IMU and a receiver on one time
  // grid gave a 10 times too small sigma), and from it the sigma of a
  // time-delay estimate, var = (1 - rho^2) / (N rho |rho''|) (Carter,
  // "Coherence and time delay estimation", Proc. IEEE 75(2), 1987, in its
  // large-N form).
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  for (int j = -kFitHalfWidth; j <= kFitHalfWidth; ++j) {
    const Eigen::Vector3d row(1.0, j, static_cast<double>(j) * j);
    A += row * row.transpose();
    y += row * rho[best + j + steps];
  }
  const Eigen::Vector3d c = A.ldlt().solve(y);
  if (!(c.z() < 0.0)) return e;
  const double shift = std::clamp(-c.y() / (2.0 * c.z()), -1.0 * kFitHalfWidth, 1.0 * kFitHalfWidth);
  const double curv = 2.0 * c.z() / (kGrid_s * kGrid_s);  // per s^2
  const double r = e.correlation;
  e.offset_s = kGrid_s * (best + shift);
  e.sigma_s = std::sqrt((1 - r * r) / (e.fixes * r * -curv));
  e.found = true;
  return e;
}

}  // namespace

TimeOffsetEstimate estimate_time_offset(const std::vector<ImuSample>& imu, const std::vector<GpsSample>& gps,
                                        const Eigen::Vector3d& forward_b, double max_offset_s,
                                        double min_speed_mps) {
  TimeOffsetEstimate e;
  if (imu.size() < 2 || gps.size() < 2) return e;
  const Integrals in = integrals(imu, forward_b.normalized());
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
  e.course = search(in.t_s, in.yaw, course, max_offset_s);
  e.speed = search(in.t_s, in.fwd, speed, max_offset_s);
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
  if (!cfg.reprocess.time_offset_search) return {};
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
  GpsConfig& gps = cfg.filter.gps;
  const char* from = e.from_speed ? "speed" : "course";
  if (!e.found) {
    std::snprintf(line, sizeof line, "gps.time_offset_s: not found in the recording, stays %.4f s\n", gps.time_offset_s);
  } else if (cfg.filter.states.gps_time_offset) {
    std::snprintf(line, sizeof line, "gps.time_offset_s: %.4f s from the %s, the time-offset state's start\n",
                  e.offset_s, from);
    gps.time_offset_s = e.offset_s;
    // Found independently of the lever arm, it tells the state apart from
    // the lever arm's along-track part (l_x = v dt at one speed).
    if (e.sigma_s < gps.time_offset_sigma_s) {
      out += line;
      std::snprintf(line, sizeof line, "gps.time_offset_sigma_s: %.4f s, the search's\n", e.sigma_s);
      gps.time_offset_sigma_s = e.sigma_s;
    }
  } else if (std::abs(e.offset_s - gps.time_offset_s) > kSignificant * e.sigma_s) {
    // Without the state the offset is a fixed correction: changed only when
    // the recording shows the configured one wrong.
    std::snprintf(line, sizeof line,
                  "gps.time_offset_s: %.4f s from the %s, a fixed correction (%.4f s configured, %.0f sigma off; "
                  "the gps_time_offset state would refine it)\n",
                  e.offset_s, from, gps.time_offset_s, std::abs(e.offset_s - gps.time_offset_s) / e.sigma_s);
    gps.time_offset_s = e.offset_s;
  } else {
    std::snprintf(line, sizeof line, "gps.time_offset_s: stays %.4f s (the recording's is within %.0f sigma)\n",
                  gps.time_offset_s, kSignificant);
  }
  return out + line;
}

}  // namespace navd::runtime

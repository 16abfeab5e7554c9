#include "tools/sim/receiver_events.h"

#include <cmath>

#include "tools/sim/random.h"

namespace navd::sim {
namespace {
enum Stream : std::uint32_t { kReceiverStream = 6 };

double exponential(Normal& rng, double mean) { return -mean * std::log(1.0 - rng.uniform(0.0, 1.0)); }

// Poisson event starts over [0, duration] at rate_per_h, with durations in span.
std::vector<std::array<double, 2>> poisson_spans(Normal& rng, double rate_per_h,
                                                 const std::array<double, 2>& span, double duration_s) {
  std::vector<std::array<double, 2>> out;
  if (rate_per_h <= 0.0) return out;
  for (double t = exponential(rng, 3600.0 / rate_per_h); t < duration_s;
       t += exponential(rng, 3600.0 / rate_per_h)) {
    out.push_back({t, t + rng.uniform(span[0], span[1])});
  }
  return out;
}
}  // namespace

int fix_code(int state) { return state == 0 ? 4 : state == 1 ? 5 : 1; }

const FixSpan* ReceiverEvents::fix_at(double t_s) const {
  for (const FixSpan& f : fixes)
    if (t_s >= f.t0_s && t_s < f.t1_s) return &f;
  return fixes.empty() ? nullptr : &fixes.back();
}

Eigen::Vector3d ReceiverEvents::multipath_at(double t_s) const {
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  for (const MultipathJump& j : multipath)
    if (t_s >= j.t0_s && t_s < j.t1_s) d += j.dr_n_m;
  return d;
}

ReceiverEvents draw_receiver_events(const ReceiverLevels& levels, double rate_hz,
                                    double duration_s, std::uint64_t seed) {
  Normal rng(seed, kReceiverStream);
  ReceiverEvents e;
  e.rate_hz = rate_hz;
  if (levels.rate_choices_hz[0] > 0.0) {
    e.rate_hz = rng.uniform(0.0, 1.0) < 0.5 ? levels.rate_choices_hz[0] : levels.rate_choices_hz[1];
  }
  if (levels.sigma_spread > 0.0) {
    e.sigma_factor = rng.uniform(1.0 - levels.sigma_spread, 1.0 + levels.sigma_spread);
  }
  if (levels.fix_switching) {
    int state = 0;  // the run starts RTK fixed
    for (double t = 0.0; t <= duration_s;) {
      const double t1 = t + exponential(rng, levels.mean_duration_s[state]);
      e.fixes.push_back({t, t1, state});
      t = t1;
      state = (state + 1 + (rng.uniform(0.0, 1.0) < 0.5 ? 0 : 1)) % 3;
    }
  }
  for (const auto& span : poisson_spans(rng, levels.multipath_per_h, levels.multipath_s, duration_s)) {
    const double size = levels.multipath_m[0] *
                        std::pow(levels.multipath_m[1] / levels.multipath_m[0], rng.uniform(0.0, 1.0));
    Eigen::Vector3d dir(rng(1.0), rng(1.0), 0.5 * rng(1.0));
    e.multipath.push_back({span[0], span[1], size * dir.normalized()});
  }
  e.outages_s = poisson_spans(rng, levels.outages_per_h, levels.outage_s, duration_s);
  return e;
}

}  // namespace navd::sim

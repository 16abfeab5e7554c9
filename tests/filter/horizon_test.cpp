// The delayed-horizon contract (filter/navigator.h): GPS that arrives late,
// but within the horizon, is fused as if it had come at once; later GPS is
// counted late and not fused; a zero horizon; the output predictor against
// the delayed filter; IMU gaps, flagged samples and a full delay line.
#include <gtest/gtest.h>

#include <algorithm>

#include "filter/navigator.h"
#include "runtime/feed_loop.h"
#include "runtime/magnetic_setup.h"
#include "van_replay.h"

namespace navd {
namespace {

using test::index_at;
using test::replay;
using test::van_150s;

constexpr std::int64_t kMs = 1'000'000;

int fused_gps(const Navigator& nav) { return static_cast<int>(nav.counters().fused[static_cast<int>(MeasType::GpsPos)]); }

TEST(Horizon, GpsLateWithinTheHorizonGivesTheSameDelayedEstimate) {
  const sim::Simulation& s = van_150s();
  const FilterConfig& cfg = s.config.filter;
  const MagneticReference ref = runtime::magnetic_reference(cfg);
  std::int64_t latency = 0;
  for (const GpsSample& g : s.gps) latency = std::max(latency, g.t_rx_ns - g.t_ns);
  // Later still, but 10 ms inside the horizon.
  const std::int64_t late = s_to_ns(cfg.filter.delay_horizon_s) - latency - 10 * kMs;
  ASSERT_GT(late, 50 * kMs);
  Navigator prompt(cfg, &ref), delayed(cfg, &ref);
  std::size_t gp = 0, mp = 0, gd = 0, md = 0;
  long compared = 0, different = 0;
  for (std::size_t k = 0; k < s.imu.size(); ++k) {
    replay(prompt, s, k, k + 1, gp, mp, [](std::size_t) {});
    replay(delayed, s, k, k + 1, gd, md, [](std::size_t) {}, late);
    if (!prompt.aligned()) continue;
    ASSERT_TRUE(delayed.aligned()) << "k = " << k;
    ++compared;
    const FilterState &a = prompt.state(), &b = delayed.state();
    different += !(a.nav.r_e_m == b.nav.r_e_m && a.nav.v_e_mps == b.nav.v_e_mps &&
                   a.nav.q_b_e.coeffs() == b.nav.q_b_e.coeffs() && prompt.covariance() == delayed.covariance());
  }
  EXPECT_GT(compared, 20000);
  EXPECT_EQ(different, 0) << "the delayed estimate must not depend on when, within the horizon, GPS arrives";
  EXPECT_EQ(delayed.counters().gps_late, 0);
  EXPECT_EQ(fused_gps(delayed), fused_gps(prompt));
  EXPECT_GT(fused_gps(delayed), 500);
}

TEST(Horizon, GpsLaterThanTheHorizonIsCountedLateAndNotFused) {
  const sim::Simulation& s = van_150s();
  FilterConfig cfg = s.config.filter;
  cfg.align.mode = AlignMode::Static;  // aligned from the levelling window, before any late fix matters
  const MagneticReference ref = runtime::magnetic_reference(cfg);
  Navigator nav(cfg, &ref);
  std::size_t g = 0, m = 0;
  std::int64_t pushed_after_alignment = 0;
  const std::int64_t late = s_to_ns(cfg.filter.delay_horizon_s) + 100 * kMs;
  for (std::size_t k = 0; k < s.imu.size(); ++k) {
    const std::size_t before = g;
    const bool was_aligned = nav.aligned();
    replay(nav, s, k, k + 1, g, m, [](std::size_t) {}, late);
    if (was_aligned) pushed_after_alignment += static_cast<std::int64_t>(g - before);
  }
  ASSERT_TRUE(nav.aligned());
  EXPECT_GT(pushed_after_alignment, 500);
  EXPECT_EQ(nav.counters().gps_late, pushed_after_alignment);
  EXPECT_EQ(fused_gps(nav), 0);
}

// A receiver whose stamps are off its fixes' time of validity by a known
// offset (gps.time_offset_s, the state off: a fixed correction): each fix
// is fused at the epoch of its validity, carried over the same fraction of
// a period, so the run is the one with honest stamps. Carried over the
// whole offset instead, the velocity's arc in the van's turns and the lever
// arm's rotation moved the estimate by millimetres to centimetres.
TEST(Horizon, AFixIsFusedAtTheEpochOfItsTimeOfValidity) {
  const sim::Simulation& s = van_150s();
  const MagneticReference ref = runtime::magnetic_reference(s.config.filter);
  Navigator honest(s.config.filter, &ref);
  std::size_t g = 0, m = 0;
  std::vector<Eigen::Vector3d> r_honest(s.imu.size(), Eigen::Vector3d::Zero());
  std::vector<bool> aligned(s.imu.size(), false);
  replay(honest, s, 0, s.imu.size(), g, m, [&](std::size_t k) {
    r_honest[k] = honest.state().nav.r_e_m;
    aligned[k] = honest.aligned();
  });
  // Stamped 0.1 s before their validity (valid at stamp + 0.1 s), and 40 ms
  // after it (arriving no earlier than the stamp).
  for (const double offset_s : {0.1, -0.04}) {
    sim::Simulation shifted = s;
    for (GpsSample& f : shifted.gps) {
      f.t_ns -= s_to_ns(offset_s);
      f.t_rx_ns = std::max(f.t_rx_ns, f.t_ns);
    }
    FilterConfig cfg = s.config.filter;
    cfg.gps.time_offset_s = offset_s;
    Navigator nav(cfg, &ref);
    g = m = 0;
    double worst_m = 0.0;
    long compared = 0;
    replay(nav, shifted, 0, shifted.imu.size(), g, m, [&](std::size_t k) {
      if (!nav.aligned() || !aligned[k]) return;
      ++compared;
      worst_m = std::max(worst_m, (nav.state().nav.r_e_m - r_honest[k]).norm());
    });
    EXPECT_GT(compared, 20000) << offset_s;
    EXPECT_LT(worst_m, 1e-6) << "offset " << offset_s << " s";
    EXPECT_EQ(fused_gps(nav), fused_gps(honest)) << offset_s;
    EXPECT_EQ(nav.counters().gps_late, honest.counters().gps_late) << offset_s;
  }
}

TEST(Horizon, ZeroHorizonOutputIsTheDelayedEstimate) {
  const sim::Simulation& s = van_150s();
  FilterConfig cfg = s.config.filter;
  cfg.filter.delay_horizon_s = 0.0;
  cfg.filter.output_point_b_m.setZero();
  const MagneticReference ref = runtime::magnetic_reference(cfg);
  Navigator nav(cfg, &ref);
  std::size_t g = 0, m = 0;
  long compared = 0, different = 0;
  Solution sol;
  // The fixes come when they are valid: a zero horizon has no room for latency.
  sim::Simulation at_once = s;
  for (GpsSample& f : at_once.gps) f.t_rx_ns = f.t_ns;
  replay(nav, at_once, 0, at_once.imu.size(), g, m, [&](std::size_t k) {
    if (!nav.solution(sol)) return;
    ++compared;
    different += !(sol.t_ns == at_once.imu[k].t_ns && nav.state().nav.t_ns == sol.t_ns &&
                   sol.r_e_m == nav.state().nav.r_e_m);
  });
  EXPECT_GT(compared, 20000);
  EXPECT_EQ(different, 0);
  EXPECT_EQ(nav.counters().gps_late, 0);
  EXPECT_GT(fused_gps(nav), 500);
  // And any latency at all is too late.
  Navigator late_nav(cfg, &ref);
  g = m = 0;
  replay(late_nav, s, 0, s.imu.size(), g, m, [](std::size_t) {});
  EXPECT_GT(late_nav.counters().gps_late, 500);
}

// Without corrections (no aiding after alignment) the output predictor at t
// is the state the delayed filter reaches at t: the same mechanization with
// the same sensor errors over the same samples.
struct Unaided {
  static constexpr double kGpsUntil_s = 80.0;
  FilterConfig cfg;
  sim::Simulation sim;
  Unaided() : cfg(van_150s().config.filter), sim(van_150s()) {
    cfg.constraints.zupt = cfg.constraints.zaru = cfg.constraints.nhc = false;
    cfg.states.accel_temp = false;  // no temperature measurements either
    cfg.mag.mode = MagMode::Off;
    cfg.filter.output_point_b_m.setZero();
    // GPS only for the alignment (in motion, once the van drives at 60 s).
    const std::int64_t stop = sim.imu[index_at(sim, kGpsUntil_s)].t_ns;
    std::vector<GpsSample> kept;
    for (const GpsSample& g : sim.gps)
      if (g.t_rx_ns < stop) kept.push_back(g);
    sim.gps = kept;
  }
};

TEST(Horizon, OutputPredictorEqualsTheDelayedFilterOnceTheHorizonCatchesUp) {
  const Unaided u;
  Navigator nav(u.cfg, nullptr);
  std::size_t g = 0, m = 0;
  std::vector<Solution> out(u.sim.imu.size());
  std::vector<bool> have(u.sim.imu.size(), false);
  std::size_t delayed_k = 0;
  long compared = 0;
  double worst_m = 0.0;
  const std::int64_t from = s_to_ns(Unaided::kGpsUntil_s + 1.0);  // after the last GPS update
  std::int64_t updates_from = -1;
  replay(nav, u.sim, 0, u.sim.imu.size(), g, m, [&](std::size_t k) {
    have[k] = nav.solution(out[k]);
    if (!have[k] || u.sim.imu[k].t_ns < from) return;
    if (updates_from < 0) updates_from = nav.counters().updates;
    while (u.sim.imu[delayed_k].t_ns < nav.state().nav.t_ns) ++delayed_k;
    if (!have[delayed_k] || u.sim.imu[delayed_k].t_ns < from) return;
    ++compared;
    worst_m = std::max(worst_m, (out[delayed_k].r_e_m - nav.state().nav.r_e_m).norm());
  });
  EXPECT_GT(compared, 10000);
  EXPECT_EQ(nav.counters().updates, updates_from) << "no correction in the compared stretch";
  // The gravity caches of the two tracks differ by < 1e-10 m/s^2.
  EXPECT_LT(worst_m, 1e-6);
}

TEST(Horizon, ALongImuGapIsCoastedOverNotIntegrated) {
  Unaided u;
  // A 0.5 s hole at 100 s, while the van moves, unaided.
  const std::size_t a = index_at(u.sim, 100.0), b = index_at(u.sim, 100.5);
  const std::int64_t gap_start = u.sim.imu[a - 1].t_ns, gap_end = u.sim.imu[b].t_ns;
  u.sim.imu.erase(u.sim.imu.begin() + static_cast<std::ptrdiff_t>(a), u.sim.imu.begin() + static_cast<std::ptrdiff_t>(b));
  Navigator nav(u.cfg, nullptr);
  std::size_t g = 0, m = 0;
  NavState before, after;
  replay(nav, u.sim, 0, u.sim.imu.size(), g, m, [&](std::size_t) {
    if (nav.state().nav.t_ns == gap_start) before = nav.state().nav;
    if (nav.state().nav.t_ns == gap_end) after = nav.state().nav;
  });
  ASSERT_EQ(before.t_ns, gap_start);
  ASSERT_EQ(after.t_ns, gap_end);
  EXPECT_EQ(nav.counters().imu_coasted, 1);
  EXPECT_GE(nav.counters().imu_gaps, 1);
  const double dt = ns_to_s(gap_end - gap_start);
  EXPECT_LT((after.r_e_m - (before.r_e_m + before.v_e_mps * dt)).norm(), 1e-6) << "position coasts on the velocity";
  EXPECT_EQ(after.v_e_mps, before.v_e_mps);
  EXPECT_EQ(after.q_b_e.coeffs(), before.q_b_e.coeffs());
  EXPECT_GT(nav.covariance().diagonal().head<3>().minCoeff(), 0.0);
}

TEST(Horizon, AShortGapIsIntegratedAcross) {
  Unaided u;
  const std::size_t a = index_at(u.sim, 100.0);
  u.sim.imu.erase(u.sim.imu.begin() + static_cast<std::ptrdiff_t>(a));  // one lost sample
  Navigator nav(u.cfg, nullptr);
  std::size_t g = 0, m = 0;
  replay(nav, u.sim, 0, u.sim.imu.size(), g, m, [](std::size_t) {});
  EXPECT_EQ(nav.counters().imu_gaps, 1);
  EXPECT_EQ(nav.counters().imu_coasted, 0);
}

// A saturated sample is clipped: the filter leaves it out, as if lost.
TEST(Horizon, ASaturatedImuSampleIsLeftOutAsIfLost) {
  const sim::Simulation& s = van_150s();
  const MagneticReference ref = runtime::magnetic_reference(s.config.filter);
  sim::Simulation flagged = s, lost = s;
  const std::size_t k = index_at(s, 90.0);
  flagged.imu[k].flags.saturated = true;
  flagged.imu[k].f_b_mps2 *= 100.0;
  lost.imu.erase(lost.imu.begin() + static_cast<std::ptrdiff_t>(k));
  Navigator a(s.config.filter, &ref), b(s.config.filter, &ref);
  std::size_t ga = 0, ma = 0, gb = 0, mb = 0;
  replay(a, flagged, 0, flagged.imu.size(), ga, ma, [](std::size_t) {});
  replay(b, lost, 0, lost.imu.size(), gb, mb, [](std::size_t) {});
  EXPECT_EQ(a.counters().imu_saturated, 1);
  EXPECT_EQ(a.state().nav.r_e_m, b.state().nav.r_e_m);
  EXPECT_EQ(a.covariance(), b.covariance());
}

TEST(Horizon, SaturatedMagnetometerSamplesAreNotFused) {
  sim::Simulation s = van_150s();
  for (MagSample& m : s.mag) m.flags.saturated = true;
  const MagneticReference ref = runtime::magnetic_reference(s.config.filter);
  Navigator nav(s.config.filter, &ref);
  std::size_t g = 0, m = 0;
  replay(nav, s, 0, s.imu.size(), g, m, [](std::size_t) {});
  ASSERT_TRUE(nav.aligned());
  EXPECT_EQ(nav.counters().mag_saturated, static_cast<std::int64_t>(s.mag.size()));
  EXPECT_EQ(nav.counters().fused[static_cast<int>(MeasType::MagVector)], 0);
}

// IMU samples faster than imu.rate_hz says overfill the delay line: the
// oldest is processed early and counted, none is lost.
TEST(Horizon, AFullDelayLineIsCountedAndLosesNoSample) {
  const sim::Simulation& s = van_150s();
  FilterConfig cfg = s.config.filter;
  cfg.imu.rate_hz /= 4.0;
  cfg.constraints.static_window_s *= 4.0;  // the same number of samples
  const MagneticReference ref = runtime::magnetic_reference(cfg);
  Navigator nav(cfg, &ref);
  std::size_t g = 0, m = 0;
  replay(nav, s, 0, s.imu.size(), g, m, [](std::size_t) {});
  const std::size_t capacity = delay_line_capacity(cfg.filter.delay_horizon_s, cfg.imu.rate_hz);
  const auto per_horizon = static_cast<std::size_t>(cfg.filter.delay_horizon_s * s.scenario.imu.rate_hz);
  ASSERT_GT(per_horizon, capacity);
  EXPECT_GT(nav.counters().imu_overflow, 0);
  ASSERT_TRUE(nav.aligned());
  // Every sample reached the delayed filter: it lags by one capacity.
  EXPECT_EQ(nav.state().nav.t_ns, s.imu[s.imu.size() - capacity - 1].t_ns);
}

// The "new solution" signal: output_t_ns() is the time solution() would
// give, the newest sample's, without computing it; the feeding loop asks for
// a solution only on the output grid.
TEST(Horizon, OutputTimeTellsWhenASolutionIsDue) {
  const sim::Simulation& s = van_150s();
  const MagneticReference ref = runtime::magnetic_reference(s.config.filter);
  Navigator nav(s.config.filter, &ref);
  std::size_t g = 0, m = 0;
  long compared = 0, different = 0;
  Solution sol;
  replay(nav, s, 0, s.imu.size(), g, m, [&](std::size_t k) {
    if (!nav.aligned()) return;
    ++compared;
    different += nav.output_t_ns() != s.imu[k].t_ns || !nav.solution(sol) || sol.t_ns != nav.output_t_ns();
  });
  EXPECT_GT(compared, 20000);
  EXPECT_EQ(different, 0);

  NavdConfig cfg = s.config;
  cfg.filter.filter.output_rate_hz = 10.0;
  std::vector<std::int64_t> times;
  runtime::FeedLoop loop(cfg, &ref, false, {[&](const Solution& x) { times.push_back(x.t_ns); }, {}});
  std::size_t gi = 0, mi = 0;
  for (const ImuSample& x : s.imu) {
    while (gi < s.gps.size() && s.gps[gi].t_rx_ns <= x.t_ns) loop.gps(s.gps[gi++]);
    while (mi < s.mag.size() && s.mag[mi].t_ns <= x.t_ns) loop.mag(s.mag[mi++]);
    loop.imu(x);
  }
  const double aligned_s = loop.result().aligned_at_s;
  ASSERT_FALSE(times.empty());
  // One at the alignment, then one on each point of the 0.1 s grid (the
  // van's IMU samples lie on it).
  EXPECT_EQ(times.front(), s_to_ns(aligned_s));
  EXPECT_NEAR(static_cast<double>(times.size()), (ns_to_s(s.imu.back().t_ns) - aligned_s) * 10.0 + 1.0, 1.0);
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_EQ(times[i] % (100 * kMs), 0) << i;
  for (std::size_t i = 2; i < times.size(); ++i) EXPECT_EQ(times[i] - times[i - 1], 100 * kMs) << i;
}

TEST(DelayLine, CapacityFollowsTheDocumentedFormula) {
  EXPECT_EQ(delay_line_capacity(0.2, 200.0), 96u);
  EXPECT_EQ(delay_line_capacity(0.0, 200.0), 16u);
  EXPECT_EQ(delay_line_capacity(0.25, 10.0), 21u);
  FilterConfig c;
  const DelayLine d(c);
  EXPECT_EQ(d.imu.capacity(), delay_line_capacity(c.filter.delay_horizon_s, c.imu.rate_hz));
  EXPECT_EQ(d.gps.capacity(), delay_line_capacity(c.filter.delay_horizon_s, kMaxGpsRate_hz));
  EXPECT_EQ(d.mag.capacity(), delay_line_capacity(c.filter.delay_horizon_s, kMaxMagRate_hz));
}

TEST(RingBuffer, EmptyFullAndWrapAround) {
  RingBuffer<int> r(3);
  EXPECT_TRUE(r.empty());
  EXPECT_FALSE(r.full());
  EXPECT_TRUE(r.push(1));
  EXPECT_TRUE(r.push(2));
  EXPECT_TRUE(r.push(3));
  EXPECT_TRUE(r.full());
  EXPECT_EQ(r.front(), 1);
  EXPECT_EQ(r.back(), 3);
  // Full: the oldest goes, and push says so.
  EXPECT_FALSE(r.push(4));
  EXPECT_EQ(r.size(), 3u);
  EXPECT_EQ(r.front(), 2);
  // Around the end of the storage, in order.
  r.pop();
  r.pop();
  EXPECT_TRUE(r.push(5));
  EXPECT_TRUE(r.push(6));
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], 4);
  EXPECT_EQ(r[1], 5);
  EXPECT_EQ(r[2], 6);
  for (int i = 0; i < 3; ++i) r.pop();
  EXPECT_TRUE(r.empty());
  EXPECT_THROW(RingBuffer<int>(0), std::invalid_argument);
}

}  // namespace
}  // namespace navd

// The Navigator on simulated van drives: no heap allocation per sample,
// bit-identical reruns, and centimetre-free accuracy on error-free data.
#include "filter/navigator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "tests/support/alloc_counter.h"
#include "runtime/magnetic_setup.h"
#include "filter_fixtures.h"
#include "tools/sim/simulator.h"

namespace navd {
namespace {


// Feeds a simulation to the navigator in arrival order (GPS at its receive
// time) and calls after(k) after IMU sample k.
void replay(Navigator& nav, const sim::Simulation& s, std::size_t first, std::size_t last,
            std::size_t& gps_next, std::size_t& mag_next,
            const std::function<void(std::size_t)>& after) {
  for (std::size_t k = first; k < last && k < s.imu.size(); ++k) {
    const std::int64_t t = s.imu[k].t_ns;
    while (gps_next < s.gps.size() && s.gps[gps_next].t_rx_ns <= t) nav.push_gps(s.gps[gps_next++]);
    while (mag_next < s.mag.size() && s.mag[mag_next].t_ns <= t) nav.push_mag(s.mag[mag_next++]);
    nav.push_imu(s.imu[k]);
    after(k);
  }
}

std::size_t index_at(const sim::Simulation& s, double t_s) {
  return static_cast<std::size_t>(t_s * s.scenario.imu.rate_hz + 0.5);
}

const sim::Simulation& van_150s() {
  static const sim::Simulation s = sim::simulate(sim::load_scenario("van"), 7, 150.0);
  return s;
}

// Aligned at rest, then 10 s at rest (ZUPT, ZARU) and 70 s of driving (GPS,
// magnetometer, NHC, turns) without one allocation.
TEST(Navigator, NoHeapAllocationPerSampleAfterAlignment) {
  const sim::Simulation& s = van_150s();
  const FilterConfig& cfg = s.config.filter;
  const MagneticReference mag_ref = runtime::magnetic_reference(cfg);
  Navigator nav(cfg, &mag_ref);
  std::size_t g = 0, m = 0;
  Solution sol;
  UpdateRecord records[64];
  long drained = 0;
  // Made once: a std::function holding these captures allocates itself.
  const std::function<void(std::size_t)> step = [&](std::size_t) {
    nav.solution(sol);
    drained += nav.drain_updates(records, 64);
  };
  replay(nav, s, 0, index_at(s, 50.0), g, m, step);
  ASSERT_TRUE(nav.aligned());
  const NavCounters before = nav.counters();
  test::start_counting_allocations();
  replay(nav, s, index_at(s, 50.0), index_at(s, 140.0), g, m, step);
  const long allocations = test::stop_counting_allocations();
  const NavCounters& after = nav.counters();
  std::printf("[ allocations ] %ld over %lld IMU, %lld GPS, %lld mag samples (%lld updates)\n",
              allocations, static_cast<long long>(after.imu_samples - before.imu_samples),
              static_cast<long long>(after.gps_received - before.gps_received),
              static_cast<long long>(after.mag_received - before.mag_received),
              static_cast<long long>(after.updates - before.updates));
  EXPECT_EQ(allocations, 0);
  // The window did exercise every kind of update.
  EXPECT_GT(after.fused[static_cast<int>(MeasType::GpsPos)],
            before.fused[static_cast<int>(MeasType::GpsPos)]);
  EXPECT_GT(after.fused[static_cast<int>(MeasType::MagVector)],
            before.fused[static_cast<int>(MeasType::MagVector)]);
  EXPECT_GT(after.fused[static_cast<int>(MeasType::Zupt)],
            before.fused[static_cast<int>(MeasType::Zupt)]);
  EXPECT_GT(after.fused[static_cast<int>(MeasType::Nhc)],
            before.fused[static_cast<int>(MeasType::Nhc)]);
  EXPECT_GT(drained, 0);
}

// The counter itself sees allocations, or the test above could not fail.
TEST(Navigator, AllocationCounterCountsMallocAndNew) {
  test::start_counting_allocations();
  std::vector<double> v(1000, 1.0);
  const Eigen::MatrixXd M = Eigen::MatrixXd::Random(50, 50);
  const long n = test::stop_counting_allocations();
  EXPECT_EQ(n, 2);
  EXPECT_GT(M.norm() + v[999], 0.0);
}

bool same(const Solution& a, const Solution& b) {
  return a.t_ns == b.t_ns && a.status == b.status && a.r_e_m == b.r_e_m && a.v_n_mps == b.v_n_mps &&
         a.rpy_rad == b.rpy_rad && a.P_nav_n == b.P_nav_n && a.sigma == b.sigma &&
         a.position.lat_rad == b.position.lat_rad && a.position.lon_rad == b.position.lon_rad &&
         a.position.h_m == b.position.h_m && a.estimate.imu.b_a_mps2 == b.estimate.imu.b_a_mps2 &&
         a.estimate.imu.b_g_radps == b.estimate.imu.b_g_radps;
}

TEST(Navigator, SameSamplesGiveBitIdenticalSolutions) {
  const sim::Simulation& s = van_150s();
  const FilterConfig& cfg = s.config.filter;
  const MagneticReference mag_ref = runtime::magnetic_reference(cfg);
  Navigator c(cfg, &mag_ref), d(cfg, &mag_ref);
  std::size_t gc = 0, mc = 0, gd = 0, md = 0;
  long compared = 0, different = 0;
  Solution sa, sb;
  for (std::size_t k = 0; k < s.imu.size(); ++k) {
    replay(c, s, k, k + 1, gc, mc, [](std::size_t) {});
    replay(d, s, k, k + 1, gd, md, [](std::size_t) {});
    const bool hc = c.solution(sa), hd = d.solution(sb);
    ASSERT_EQ(hc, hd);
    if (!hc) continue;
    ++compared;
    different += !same(sa, sb);
  }
  std::printf("[ determinism ] %ld solutions compared, %ld differ\n", compared, different);
  EXPECT_GT(compared, 20000);
  EXPECT_EQ(different, 0);
}

// Error-free sensors: the estimate converges onto the truth.
TEST(Navigator, ErrorFreeVanIsWithinMillimetresAndMillidegreesAfter120s) {
  sim::Scenario sc = sim::load_scenario("van");
  sc.perfect = true;
  const sim::Simulation s = sim::simulate(sc, 1, 125.0);
  const FilterConfig& cfg = s.config.filter;
  const MagneticReference mag_ref = runtime::magnetic_reference(cfg);
  Navigator nav(cfg, &mag_ref);
  std::size_t g = 0, m = 0;
  const std::size_t k120 = index_at(s, 120.0);
  replay(nav, s, 0, k120 + 1, g, m, [](std::size_t) {});
  Solution sol;
  ASSERT_TRUE(nav.solution(sol));
  const NavState& truth = s.truth[k120];
  ASSERT_EQ(sol.t_ns, truth.t_ns);
  const double dr = (sol.r_e_m - truth.r_e_m).norm();
  const Eigen::Matrix3d C_e_n =
      earth::C_n_e(sol.position.lat_rad, sol.position.lon_rad).transpose();
  const Eigen::Matrix3d C_true_n =
      C_e_n * truth.q_b_e.toRotationMatrix() * cfg.imu.C_b_v.transpose();
  const Eigen::Matrix3d C_sol_n = euler_to_C_b_n(sol.rpy_rad.x(), sol.rpy_rad.y(), sol.rpy_rad.z());
  const double datt = test::angle_between(C_true_n, C_sol_n);
  const double dv = (sol.v_n_mps - C_e_n * truth.v_e_mps).norm();
  std::printf(
      "[ error-free van at 120 s ] position %.2e m, velocity %.2e m/s, attitude %.2e deg; speed "
      "%.1f m/s\n",
      dr, dv, datt / kDegToRad, truth.v_e_mps.norm());
  EXPECT_GT(truth.v_e_mps.norm(), 3.0);  // moving, not parked
  EXPECT_LT(dr, 2e-3);
  EXPECT_LT(datt, 0.002 * kDegToRad);
  EXPECT_EQ(sol.status, NavStatus::Aided);
}

}  // namespace
}  // namespace navd

namespace navd {
namespace {

// A GPS that jumps 50 m and stays there is first rejected by the gate; after
// gps.reset_after_rejected_s of rejections the filter resets its position to
// it, says so in its counters and status, and follows the GPS again.
TEST(Navigator, GpsThatStaysRejectedResetsThePositionToIt) {
  sim::Simulation s = van_150s();
  const double jump_m = 50.0;
  for (GpsSample& g : s.gps)
    if (g.t_ns >= s_to_ns(100.0)) g.lat_rad += jump_m / 6.37e6;
  const MagneticReference ref = runtime::magnetic_reference(s.config.filter);
  Navigator nav(s.config.filter, &ref);
  std::size_t gn = 0, mn = 0;
  NavStatus status_after_reset = NavStatus::Aligning;
  replay(nav, s, 0, s.imu.size(), gn, mn, [&](std::size_t) {
    if (nav.counters().gps_resets == 1 && status_after_reset == NavStatus::Aligning) status_after_reset = nav.status();
  });
  const NavCounters& c = nav.counters();
  EXPECT_GT(c.rejected[static_cast<int>(MeasType::GpsPos)], 0);
  EXPECT_EQ(c.gps_resets, 1);
  EXPECT_EQ(status_after_reset, NavStatus::Degraded);
  Solution sol;
  ASSERT_TRUE(nav.solution(sol));
  const GpsSample& last = s.gps.back();
  const double north_m = (sol.position.lat_rad - last.lat_rad) * 6.37e6;
  EXPECT_LT(std::fabs(north_m), 1.0) << "the solution follows the jumped GPS after the reset";
}

struct CountingObserver : LinearizationObserver {
  int transitions = 0, measurements = 0, n = 0, rows = 0;
  bool finite = true;
  void on_transition(std::int64_t, const StateMatrix& Phi) override {
    ++transitions;
    n = static_cast<int>(Phi.cols());
    finite &= Phi.allFinite();
  }
  void on_measurement(std::int64_t, const JacobianMatrix& H, const MeasMatrix& R) override {
    ++measurements;
    rows += static_cast<int>(H.rows());
    finite &= H.allFinite() && R.allFinite() && H.cols() == n && R.rows() == H.rows();
  }
};

// The filter hands out its own linearization (for the observability Gramian)
// and a record per gated measurement (the NIS log).
TEST(Navigator, HandsOutItsLinearizationAndUpdateRecords) {
  const sim::Simulation& s = van_150s();
  const MagneticReference ref = runtime::magnetic_reference(s.config.filter);
  Navigator nav(s.config.filter, &ref);
  CountingObserver obs;
  nav.set_observer(&obs);
  std::size_t gn = 0, mn = 0, records = 0, accepted = 0;
  UpdateRecord rec[64];
  replay(nav, s, 0, s.imu.size(), gn, mn, [&](std::size_t) {
    for (int k; (k = nav.drain_updates(rec, 64)) > 0;)
      for (int i = 0; i < k; ++i) {
        ++records;
        accepted += rec[i].accepted;
        EXPECT_TRUE(std::isfinite(rec[i].nis));
      }
  });
  const NavCounters& c = nav.counters();
  std::int64_t fused = 0, rejected = 0;
  for (int t = 0; t < kMeasTypeCount; ++t) {
    fused += c.fused[t];
    rejected += c.rejected[t];
  }
  EXPECT_EQ(static_cast<std::int64_t>(records), fused + rejected);
  EXPECT_EQ(static_cast<std::int64_t>(accepted), fused);
  EXPECT_EQ(obs.n, nav.layout().n());
  EXPECT_GT(obs.transitions, 20000) << "one transition per IMU step after alignment";
  EXPECT_GT(obs.measurements, 1000);
  EXPECT_TRUE(obs.finite);
}

}  // namespace
}  // namespace navd

// The Navigator on simulated van drives: no heap allocation per sample,
// and centimetre-free accuracy on error-free data.
#include "filter/navigator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

#include "tests/support/alloc_counter.h"
#include "runtime/magnetic_setup.h"
#include "filter_fixtures.h"
#include "van_replay.h"

namespace navd {
namespace {


using test::index_at;
using test::replay;
using test::van_150s;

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

// A GPS that jumps 50 m and stays there is first rejected by the gate. Three
// rejections in a row say the model is wrong, not the fixes: the position
// and velocity covariance is inflated and the filter follows the GPS without
// a reset, counting the inflation.
// The van drive with its GPS jumped north by jump_m from t = 100 s on.
sim::Simulation van_with_gps_jump(double jump_m) {
  sim::Simulation s = van_150s();
  for (GpsSample& g : s.gps)
    if (g.t_ns >= s_to_ns(100.0)) g.lat_rad += jump_m / 6.37e6;
  return s;
}

TEST(Navigator, GpsThatStaysRejectedInflatesTheCovarianceInsteadOfCoasting) {
  const sim::Simulation s = van_with_gps_jump(50.0);
  const MagneticReference ref = runtime::magnetic_reference(s.config.filter);
  Navigator nav(s.config.filter, &ref);
  std::size_t gn = 0, mn = 0;
  std::int64_t followed_ns = -1;
  replay(nav, s, 0, s.imu.size(), gn, mn, [&](std::size_t) {
    Solution sol;
    if (followed_ns < 0 && nav.output_t_ns() > s_to_ns(100.0) && nav.solution(sol) &&
        std::fabs((sol.position.lat_rad - s.gps[gn - 1].lat_rad) * 6.37e6) < 1.0)
      followed_ns = sol.t_ns;
  });
  const NavCounters& c = nav.counters();
  EXPECT_EQ(c.gps_resets, 0);
  EXPECT_GE(c.gps_inflations, 1);
  EXPECT_LE(c.rejected[static_cast<int>(MeasType::GpsPos)], 10);
  ASSERT_GT(followed_ns, 0) << "never followed the jumped GPS";
  EXPECT_LT(ns_to_s(followed_ns) - 100.0, 2.0) << "followed the GPS within 2 s, not after a 5 s reset";
}

// With the inflation off, after gps.reset_after_rejected_s of rejections the
// filter resets its position to the GPS, the last resort, says so in its
// counters and status, and follows the GPS again.
TEST(Navigator, GpsThatStaysRejectedResetsThePositionToIt) {
  const double jump_m = 50.0;
  sim::Simulation s = van_with_gps_jump(jump_m);
  s.config.filter.gps.inflate_after_rejections = 0;
  const MagneticReference ref = runtime::magnetic_reference(s.config.filter);
  Navigator nav(s.config.filter, &ref);
  std::size_t gn = 0, mn = 0;
  NavStatus status_after_reset = NavStatus::Aligning;
  OutputJump jump;
  replay(nav, s, 0, s.imu.size(), gn, mn, [&](std::size_t) {
    if (nav.counters().gps_resets == 1 && status_after_reset == NavStatus::Aligning) {
      status_after_reset = nav.status();
      Solution at_reset;
      nav.solution(at_reset);
      jump = at_reset.jump;
      EXPECT_EQ(jump.t_ns, at_reset.t_ns) << "the jump is published with the solution it moved";
    }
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
  // The reset's jump is published, so that a consumer can tell it from motion.
  EXPECT_NEAR(jump.dr_n_m.x(), jump_m, 2.0);
  EXPECT_LT(jump.dr_n_m.tail<2>().norm(), 2.0);
  EXPECT_LT(std::fabs(jump.dyaw_rad), 0.01);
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

namespace navd {
namespace {

// The angle (rad) between the gravity directions in body axes of two
// attitudes: their tilt difference, whatever their headings.
double tilt_between(const Eigen::Quaterniond& a_b_e, const Eigen::Quaterniond& b_b_e, const Eigen::Vector3d& r_e) {
  const Eigen::Vector3d up = r_e.normalized();
  const Eigen::Vector3d a = a_b_e.conjugate() * up, b = b_b_e.conjugate() * up;
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Position-only GNSS (a KF-GINS GNSS file) and no magnetometer, the van
// standing still for its first minute: the filter levels on the static
// window, takes the heading from the course once moving, never a pitch from
// differenced heights, and then fuses the fixes without a reset.
TEST(Navigator, PositionOnlyGnssWithoutMagnetometerAlignsLevelAndKeepsItsFixes) {
  sim::Simulation s = van_150s();
  for (GpsSample& g : s.gps) {
    g.has_velocity = g.has_vertical_velocity = false;
    g.v_n_mps.setZero();
  }
  s.config.filter.mag.mode = MagMode::Off;
  Navigator nav(s.config.filter, nullptr);
  std::size_t gn = 0, mn = s.mag.size();
  double tilt_at_alignment = -1.0, worst_tilt_driving = 0.0;
  replay(nav, s, 0, s.imu.size(), gn, mn, [&](std::size_t) {
    if (!nav.aligned()) return;
    const NavState& x = nav.state().nav;
    const NavState& truth = s.truth[index_at(s, ns_to_s(x.t_ns))];
    const double tilt = tilt_between(x.q_b_e, truth.q_b_e, truth.r_e_m);
    if (tilt_at_alignment < 0.0) tilt_at_alignment = tilt;
    else worst_tilt_driving = std::max(worst_tilt_driving, ns_to_s(x.t_ns) > 100.0 ? tilt : 0.0);
  });
  ASSERT_GE(tilt_at_alignment, 0.0) << "never aligned";
  EXPECT_LT(tilt_at_alignment * kRadToDeg, 0.2);
  EXPECT_LT(worst_tilt_driving * kRadToDeg, 0.1);
  const NavCounters& c = nav.counters();
  EXPECT_EQ(c.gps_resets, 0);
  EXPECT_LE(c.rejected[static_cast<int>(MeasType::GpsPos)], c.fused[static_cast<int>(MeasType::GpsPos)] / 100);
}

}  // namespace
}  // namespace navd

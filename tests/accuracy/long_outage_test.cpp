// A 10-minute GPS outage in a long van drive (issue 14, section 3), from
// 150 s to 750 s, with the default configuration: while it lasts the
// horizontal error stays within 3 of the filter's own sigmas (the solution
// degrades as the covariance says); when GPS returns the first fixes are
// accepted, without a reset, and the error is back under a metre within
// 10 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/accuracy/drive.h"
#include "tests/accuracy/long_drive.h"

namespace navd::test {
namespace {

constexpr double kFrom_s = 150.0, kTo_s = 750.0, kEnd_s = 800.0;

TEST(GpsOutage, TenMinutesDegradeAsTheCovarianceSaysAndRecoverWithoutAReset) {
  sim::Scenario sc = long_van(kEnd_s);
  sc.gps.outages_s = {{kFrom_s, kTo_s}};
  const sim::Simulation sim = sim::simulate(sc, 1);
  const Drive d = run_drive(sim, sim.config, 0.0);
  const NavCounters& c = d.run.counters;
  EXPECT_EQ(c.gps_resets, 0);
  EXPECT_EQ(c.numerical_faults, 0);
  EXPECT_EQ(c.gps_inflations, 0) << "no run of rejected fixes when GPS returns";

  double worst_ratio = 0.0, sigma_start = 0.0, sigma_end = 0.0, error_end = 0.0, after_max = 0.0;
  int outside = 0, during = 0, after = 0;
  for (const post::EvalEpoch& e : d.eval.epochs) {
    const double h = std::hypot(e.error(0), e.error(1)), sigma = std::hypot(e.sigma(0), e.sigma(1));
    if (e.t_s >= kFrom_s && e.t_s < kTo_s) {
      if (sigma_start == 0.0) sigma_start = sigma;
      sigma_end = sigma;
      error_end = h;
      const double ratio = std::max(std::fabs(e.error(0)) / e.sigma(0), std::fabs(e.error(1)) / e.sigma(1));
      worst_ratio = std::max(worst_ratio, ratio);
      outside += ratio > 3.0;
      ++during;
    } else if (e.t_s >= kTo_s + 10.0) {
      after_max = std::max(after_max, h);
      ++after;
    }
  }
  std::printf("[ 10-minute outage ] horizontal sigma %.3f m at its start, %.3f m at its end (error %.3f m); "
              "largest |error| / sigma north or east %.2f; epochs beyond 3 sigma %d of %d; "
              "largest horizontal error from 10 s after GPS returns %.3f m\n",
              sigma_start, sigma_end, error_end, worst_ratio, outside, during, after_max);
  ASSERT_GT(during, 50000);
  ASSERT_GT(after, 5000);
  EXPECT_GT(sigma_end, 10.0 * sigma_start) << "the covariance grows with the outage";
  EXPECT_EQ(outside, 0) << "horizontal errors beyond 3 sigma during the outage";
  EXPECT_LE(after_max, 1.0);
  for (std::size_t r = 0; r < d.solution.rows(); ++r) {
    if (d.solution.t_s(r) < kTo_s + 10.0) continue;
    ASSERT_EQ(static_cast<int>(d.solution.value(r, "status")), static_cast<int>(NavStatus::Aided))
        << "at " << d.solution.t_s(r) << " s";
  }
}

}  // namespace
}  // namespace navd::test

// The cheap version of the soak (issue 14, section 3; scripts/soak runs the
// day): a 30-minute drive, three laps of the van. The covariance examined
// once a second stays symmetric positive definite with a bounded condition
// number, and the position, velocity and attitude NEES lie inside the
// two-sided 95 % chi-square band at most epochs.
#include <gtest/gtest.h>

#include <cstdio>

#include "tests/accuracy/long_drive.h"
#include "tests/accuracy/soak.h"

namespace navd::test {
namespace {

TEST(Soak, HalfHourKeepsTheCovarianceSymmetricPositiveDefiniteAndTheNeesInItsBand) {
  const sim::Simulation sim = sim::simulate(long_van(1800.0), 1);
  const SoakResult r = soak(sim, sim.config, 120.0);
  std::printf("[ soak 30 min ] %zu checks, not SPD %zu, max asymmetry %.3g, min eigenvalue %.3g, "
              "max condition %.3g (correlation %.3g); NEES mean pos/vel/att %.2f %.2f %.2f, inside [%.3f, %.2f] "
              "%.3f %.3f %.3f\n",
              r.P.checks, r.P.not_spd, r.P.max_asymmetry, r.P.min_eigenvalue, r.P.max_condition,
              r.P.max_condition_correlation, r.all.mean_nees[0], r.all.mean_nees[1], r.all.mean_nees[2],
              r.band_lo, r.band_hi, r.all.inside[0], r.all.inside[1], r.all.inside[2]);
  EXPECT_GT(r.P.checks, 1700u);
  EXPECT_EQ(r.P.not_spd, 0u);
  EXPECT_GT(r.P.min_eigenvalue, 0.0);
  EXPECT_LT(r.P.max_asymmetry, 1e-12);
  EXPECT_LT(r.P.max_condition_correlation, 1e8);
  EXPECT_EQ(r.run.counters.numerical_faults, 0);
  for (int k = 0; k < 3; ++k) EXPECT_GE(r.all.inside[k], 0.85) << "NEES " << k << " (position, velocity, attitude)";
}

}  // namespace
}  // namespace navd::test

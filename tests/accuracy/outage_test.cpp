// A 60 s GPS outage in the van drive, from 250 s to 310 s: it holds the left
// circle (259-283 s, a full turn) and the s-curve. With the non-holonomic
// constraints the horizontal error when GPS returns is at most 0.5 m; without
// them the end-of-outage errors over 20 seeds agree with the filter's own
// sigma (their RMS within 0.7 to 1.4 times the mean predicted sigma).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

constexpr double kOutageFrom_s = 250.0;
constexpr double kOutageTo_s = 310.0;
constexpr int kSeeds = 20;

// The solution's last epoch is the end of the outage: nothing after it is fed.
post::EvalEpoch end_of_outage(int seed, bool nhc) {
  sim::Scenario sc = sim::load_scenario("van");
  sc.gps.outages_s = {{kOutageFrom_s, kOutageTo_s}};
  const sim::Simulation sim = sim::simulate(sc, seed, kOutageTo_s + 1.0);
  NavdConfig cfg = sim.config;
  cfg.filter.constraints.nhc = nhc;
  DriveInputs in;
  in.until_s = kOutageTo_s;
  const Drive d = run_drive(sim, cfg, kOutageFrom_s, in);
  EXPECT_GE(d.eval.epochs.back().t_s, kOutageTo_s - 0.01) << "seed " << seed;
  EXPECT_EQ(d.run.counters.numerical_faults, 0) << "seed " << seed;
  return d.eval.epochs.back();
}

TEST(GpsOutage, WithNonHolonomicConstraintsHorizontalErrorAtMostHalfAMetre) {
  const post::EvalEpoch e = end_of_outage(1, true);
  const double horizontal = std::hypot(e.error(0), e.error(1));
  std::printf("[ outage, NHC on, seed 1 ] end of outage: north %.3f m, east %.3f m (sigma %.3f, %.3f), "
              "horizontal %.3f m (limit 0.5)\n",
              e.error(0), e.error(1), e.sigma(0), e.sigma(1), horizontal);
  EXPECT_LE(horizontal, 0.5);
}

TEST(GpsOutage, WithoutThemTheEndErrorsOverTwentySeedsMatchThePredictedSigma) {
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero(), sum_sigma = Eigen::Vector3d::Zero();
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const post::EvalEpoch e = end_of_outage(seed, false);
    sum_sq += e.error.head<3>().cwiseAbs2();
    sum_sigma += e.sigma.head<3>();
    std::printf("seed %2d: error N/E/D %7.3f %7.3f %7.3f m, sigma %.3f %.3f %.3f m\n", seed, e.error(0),
                e.error(1), e.error(2), e.sigma(0), e.sigma(1), e.sigma(2));
  }
  const Eigen::Vector3d rms = (sum_sq / kSeeds).cwiseSqrt();
  const Eigen::Vector3d mean_sigma = sum_sigma / kSeeds;
  const Eigen::Vector3d ratio = rms.cwiseQuotient(mean_sigma);
  // North and east pooled: 40 draws, so a consistent filter's ratio has a
  // spread of about 11 %; the band is the issue's.
  const double horizontal = std::sqrt((sum_sq(0) + sum_sq(1)) / (2.0 * kSeeds)) /
                            ((sum_sigma(0) + sum_sigma(1)) / (2.0 * kSeeds));
  std::printf("[ outage, NHC off, %d seeds ] RMS N/E/D %.3f %.3f %.3f m, mean sigma %.3f %.3f %.3f m, "
              "ratio %.2f %.2f %.2f, horizontal %.2f (band 0.7-1.4)\n",
              kSeeds, rms(0), rms(1), rms(2), mean_sigma(0), mean_sigma(1), mean_sigma(2), ratio(0), ratio(1),
              ratio(2), horizontal);
  EXPECT_GE(horizontal, 0.7);
  EXPECT_LE(horizontal, 1.4);
  EXPECT_GE(ratio(2), 0.7) << "down";
  EXPECT_LE(ratio(2), 1.4) << "down";
}

}  // namespace
}  // namespace navd::test

// The solution at t may use no input later than t plus the delay horizon: a
// run that stops at T must reproduce the full run up to T minus the horizon.
#include <gtest/gtest.h>

#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

TEST(Causality, TruncatedRunReproducesTheFullRunUpToTheDelayHorizon) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("van"), 1, 200.0);
  const double T = 150.0;
  const double horizon = sim.config.filter.filter.delay_horizon_s;
  const Drive full = run_drive(sim, sim.config, 0.0);
  const Drive cut = run_drive(sim, sim.config, 0.0, {true, true, T});
  const io::NavTable& a = full.solution;
  const io::NavTable& b = cut.solution;
  ASSERT_EQ(a.columns(), b.columns());
  std::size_t compared = 0;
  for (std::size_t r = 0; r < b.rows() && b.t_s(r) <= T - horizon; ++r, ++compared) {
    ASSERT_LT(r, a.rows());
    for (std::size_t c = 0; c < a.cols(); ++c)
      ASSERT_EQ(a(r, c), b(r, c)) << "row " << r << " (t = " << b.t_s(r) << " s), column " << a.columns()[c];
  }
  EXPECT_GT(compared, 20000u) << "the comparison must cover the drive after alignment";
  // And the full run does go on: the truncation really cut something.
  EXPECT_GT(a.rows(), b.rows());
}

}  // namespace
}  // namespace navd::test

// The paper's static test: the IMU at rest at roll/pitch 0/0, -30/0 and
// 0/-30 deg in turn, three minutes each. At each attitude roll and pitch are
// within 0.08 deg of the truth over its last minute (a single attitude
// cannot separate the accelerometer bias from tilt: right after levelling
// the tilt error is the horizontal bias over g, 0.06 deg for 1 mg, 0.13 deg
// for this seed's 2.2 mg y bias), and once all three have been visited the
// horizontal accelerometer biases are within 3 sigma of the truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

struct Dwell {
  const char* label;
  double from_s, to_s;  // at rest in the attitude, from the scenario's segments
};

TEST(StaticScenario, RollPitchAtEachAttitudeAndHorizontalBiasesOnceAllThreeAreVisited) {
  const sim::Simulation sim = sim::simulate(sim::load_scenario("static"), 1);
  const Drive d = run_drive(sim, sim.config, 0.0);
  // The last minute of each dwell (docs/simulator.md: 0-180 s, 200-380 s, 400-580 s).
  const Dwell dwells[] = {{"0/0", 120.0, 180.0}, {"-30/0", 320.0, 380.0}, {"0/-30", 520.0, 580.0}};
  for (const Dwell& w : dwells) {
    double worst_roll = 0.0, worst_pitch = 0.0, sum_sq = 0.0;
    int epochs = 0;
    for (const post::EvalEpoch& e : d.eval.epochs) {
      if (e.t_s < w.from_s || e.t_s > w.to_s) continue;
      worst_roll = std::max(worst_roll, std::fabs(e.error(6)));
      worst_pitch = std::max(worst_pitch, std::fabs(e.error(7)));
      sum_sq += e.error(6) * e.error(6) + e.error(7) * e.error(7);
      ++epochs;
    }
    std::printf("[ static %s ] %.0f-%.0f s: max |roll error| %.4f deg, max |pitch error| %.4f deg (limit 0.08), "
                "RMS %.4f deg\n",
                w.label, w.from_s, w.to_s, worst_roll, worst_pitch, std::sqrt(sum_sq / (2.0 * epochs)));
    EXPECT_GT(epochs, 11000) << w.label;
    EXPECT_LE(worst_roll, 0.08) << w.label;
    EXPECT_LE(worst_pitch, 0.08) << w.label;
  }
  const std::size_t last = d.solution.rows() - 1;
  const sim::SensorTruth& truth = sensor_truth_at(sim, d.solution.t_s(last));
  const char* const names[] = {"bias_ax_mps2", "bias_ay_mps2"};
  for (int i = 0; i < 2; ++i) {
    const double err = d.solution.value(last, names[i]) - truth.errors.b_a_mps2(i);
    const double sigma = d.solution.value(last, std::string("sigma_") + names[i]);
    std::printf("[ static ] at %.1f s %s error %.3e m/s^2, sigma %.3e (%.2f sigma; true bias %.3e)\n",
                d.solution.t_s(last), names[i], err, sigma, err / sigma, truth.errors.b_a_mps2(i));
    EXPECT_LE(std::fabs(err), 3.0 * sigma) << names[i];
  }
  EXPECT_EQ(d.run.counters.numerical_faults, 0);
}

}  // namespace
}  // namespace navd::test

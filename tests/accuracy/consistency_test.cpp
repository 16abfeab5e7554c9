// Filter consistency over 20 seeds of a shortened van drive: the NEES of
// position, velocity and attitude averaged across the seeds lies inside its
// two-sided 95% chi-square band at 90% of the epochs or more (Bar-Shalom, Li,
// Kirubarajan, sec. 5.4.2), and the estimated biases end within 3 sigma of
// the true ones.
#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "filter/chi_square.h"
#include "tests/accuracy/drive.h"
#include "tools/sim/scenario.h"

namespace navd::test {
namespace {

constexpr int kSeeds = 20;
constexpr double kDuration_s = 300.0;
constexpr double kFrom_s = 30.0;

TEST(Consistency, AveragedNeesInsideTheChiSquareBandAndBiasesWithinThreeSigma) {
  // Sum of the NEES over the seeds, per epoch (ns) and kind.
  std::map<std::int64_t, Eigen::Vector3d> nees_sum;
  std::map<std::int64_t, int> seeds_at;
  int bias_checks = 0, bias_outside = 0, bias_far = 0;
  const char* const bias[] = {"bias_ax_mps2", "bias_ay_mps2", "bias_az_mps2",
                              "bias_gx_radps", "bias_gy_radps", "bias_gz_radps"};
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const sim::Simulation sim = sim::simulate(sim::load_scenario("van"), seed, kDuration_s);
    NavdConfig cfg = sim.config;
    cfg.output.covariance = true;
    const Drive d = run_drive(sim, cfg, kFrom_s);
    std::cout << "seed " << seed << ": mean NEES pos " << d.eval.nees_position.mean << " vel "
              << d.eval.nees_velocity.mean << " att " << d.eval.nees_attitude.mean << "\n";
    for (const post::EvalEpoch& e : d.eval.epochs) {
      const std::int64_t t = s_to_ns(e.t_s);
      nees_sum.try_emplace(t, Eigen::Vector3d::Zero()).first->second += e.nees;
      ++seeds_at[t];
    }
    const std::size_t last = d.solution.rows() - 1;
    const sim::SensorTruth& truth = sensor_truth_at(sim, d.solution.t_s(last));
    const Eigen::Vector3d tb[2] = {truth.errors.b_a_mps2, truth.errors.b_g_radps};
    for (int i = 0; i < 6; ++i) {
      const double est = d.solution.value(last, bias[i]);
      const double sigma = d.solution.value(last, std::string("sigma_") + bias[i]);
      const double err = est - tb[i / 3](i % 3);
      ++bias_checks;
      bias_far += std::fabs(err) > 4.0 * sigma;
      if (std::fabs(err) > 3.0 * sigma) {
        ++bias_outside;
        std::cout << "seed " << seed << " " << bias[i] << ": error " << err << " sigma " << sigma << "\n";
      }
    }
  }
  const double lo = chi_square_quantile(0.025, 3 * kSeeds) / kSeeds;
  const double hi = chi_square_quantile(0.975, 3 * kSeeds) / kSeeds;
  Eigen::Vector3d inside = Eigen::Vector3d::Zero(), mean = Eigen::Vector3d::Zero();
  int epochs = 0;
  for (const auto& [t, sum] : nees_sum) {
    if (seeds_at[t] != kSeeds) continue;
    const Eigen::Vector3d avg = sum / kSeeds;
    mean += avg;
    for (int k = 0; k < 3; ++k) inside(k) += (avg(k) >= lo && avg(k) <= hi) ? 1.0 : 0.0;
    ++epochs;
  }
  ASSERT_GT(epochs, 40000) << "epochs common to all seeds";
  inside /= epochs;
  mean /= epochs;
  std::cout << "band [" << lo << ", " << hi << "] over " << epochs << " epochs; mean NEES pos/vel/att "
            << mean.transpose() << "; fraction inside " << inside.transpose() << "; biases outside 3 sigma "
            << bias_outside << " of " << bias_checks << "\n";
  EXPECT_GE(inside(0), 0.9) << "position NEES";
  EXPECT_GE(inside(1), 0.9) << "velocity NEES";
  EXPECT_GE(inside(2), 0.9) << "attitude NEES";
  // 120 draws of a consistent Gaussian estimate land outside 3 sigma at least
  // once with 28% probability, twice with 4%: more than one is a finding.
  EXPECT_LE(bias_outside, 1) << "estimated biases outside 3 sigma of the truth at the end";
  EXPECT_EQ(bias_far, 0) << "estimated biases outside 4 sigma of the truth at the end";
}

}  // namespace
}  // namespace navd::test

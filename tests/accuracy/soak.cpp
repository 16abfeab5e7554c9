#include "tests/accuracy/soak.h"

#include <Eigen/Eigenvalues>
#include <memory>

#include "filter/chi_square.h"
#include "runtime/arrival_merge.h"
#include "runtime/magnetic_setup.h"
#include "runtime/solution_csv.h"
#include "tools/sim/sim_writer.h"

namespace navd::test {
namespace {

void examine(const StateMatrix& P, CovarianceFigures& f) {
  ++f.checks;
  const Eigen::MatrixXd A = P;
  f.max_asymmetry = std::max(f.max_asymmetry, (A - A.transpose()).cwiseAbs().maxCoeff() / A.cwiseAbs().maxCoeff());
  if (A.llt().info() != Eigen::Success) ++f.not_spd;
  const Eigen::MatrixXd S = 0.5 * (A + A.transpose());
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S, Eigen::EigenvaluesOnly).eigenvalues();
  f.min_eigenvalue = std::min(f.min_eigenvalue, ev.minCoeff());
  f.max_condition = std::max(f.max_condition, ev.maxCoeff() / ev.minCoeff());
  const Eigen::VectorXd d = S.diagonal().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd C = d.asDiagonal() * S * d.asDiagonal();
  const Eigen::VectorXd ec = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(C, Eigen::EigenvaluesOnly).eigenvalues();
  f.max_condition_correlation = std::max(f.max_condition_correlation, ec.maxCoeff() / ec.minCoeff());
}

void add(SoakHour& h, const post::EvalEpoch& e, double lo, double hi, double& n) {
  for (int k = 0; k < 3; ++k) {
    h.mean_nees[k] += e.nees(k);
    h.inside[k] += (e.nees(k) >= lo && e.nees(k) <= hi) ? 1.0 : 0.0;
  }
  h.sigma_h_max_m = std::max(h.sigma_h_max_m, std::hypot(e.sigma(0), e.sigma(1)));
  n += 1.0;
}

void finish(SoakHour& h, double n) {
  for (int k = 0; k < 3; ++k) {
    h.mean_nees[k] /= n;
    h.inside[k] /= n;
  }
}

}  // namespace

SoakResult soak(const sim::Simulation& sim, const NavdConfig& cfg_in, double from_s) {
  NavdConfig cfg = cfg_in;
  cfg.output.covariance = true;
  std::unique_ptr<MagneticReference> ref;
  if (cfg.filter.mag.mode != MagMode::Off)
    ref = std::make_unique<MagneticReference>(runtime::magnetic_reference(cfg.filter));
  runtime::SolutionTable table(StateLayout(cfg.filter.states), true);
  const std::int64_t half_imu_ns = s_to_ns(0.5 / cfg.filter.imu.rate_hz);
  runtime::FeedSinks sinks;
  sinks.solution = [&](const Solution& s) {
    const std::int64_t into_second = s.t_ns % 1'000'000'000;
    if (into_second < half_imu_ns || into_second >= 1'000'000'000 - half_imu_ns) table.add(s);
  };
  runtime::FeedLoop loop(cfg, ref.get(), false, sinks);
  runtime::VectorFifo<GpsSample> gps(sim.gps);
  runtime::VectorFifo<MagSample> mag(sim.mag);
  SoakResult r;
  const std::size_t per_second = static_cast<std::size_t>(cfg.filter.imu.rate_hz);
  for (std::size_t i = 0; i < sim.imu.size(); ++i) {
    runtime::feed_in_arrival_order(sim.imu[i], gps, mag, loop);
    if (i % per_second == 0 && loop.navigator().aligned()) examine(loop.navigator().covariance(), r.P);
  }
  r.run = loop.result();

  // The truth at 10 Hz is plenty for solutions once a second.
  std::vector<NavState> truth;
  const std::size_t step = std::max<std::size_t>(1, per_second / 10);
  for (std::size_t i = 0; i < sim.truth.size(); i += step) truth.push_back(sim.truth[i]);
  const post::EvalResult eval = post::evaluate(sim::truth_table(truth), table.table(), from_s);
  r.band_lo = chi_square_quantile(0.025, 3);
  r.band_hi = chi_square_quantile(0.975, 3);
  std::vector<double> n;
  double n_all = 0.0;
  for (const post::EvalEpoch& e : eval.epochs) {
    const std::size_t h = static_cast<std::size_t>((e.t_s - from_s) / 3600.0);
    if (h >= r.hours.size()) {
      r.hours.resize(h + 1);
      n.resize(h + 1, 0.0);
    }
    add(r.hours[h], e, r.band_lo, r.band_hi, n[h]);
    add(r.all, e, r.band_lo, r.band_hi, n_all);
  }
  for (std::size_t h = 0; h < r.hours.size(); ++h) finish(r.hours[h], n[h]);
  finish(r.all, n_all);
  return r;
}

}  // namespace navd::test

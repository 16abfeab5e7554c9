// One measurement epoch through IteratedUpdate with 18 states: a GPS
// position + velocity batch (argument: max_iterations; 3 is the default, with
// the default tolerance, so it stops when converged; 1 and 2 show the cost of
// each iteration), and a magnetometer vector update forced to exactly
// 3 iterations (convergence_tol = 0). Each iteration restores the prior
// (BM_RestorePrior times that copy alone). Target: <= 10 us each.
#include <benchmark/benchmark.h>

#include "bench/filter_fixture.h"
#include "filter/chi_square.h"
#include "filter/earth.h"
#include "filter/fuse_gps.h"
#include "filter/fuse_mag.h"
#include "filter/iekf.h"
#include "runtime/magnetic_setup.h"

namespace navd::bench {
namespace {

constexpr int kStates = 18;

// The measurement the model predicts at x, plus offset: z = h(x) + offset.
template <class Model, class Set>
void measure(Model& m, const FilterState& x, const StateLayout& L, const Eigen::Vector3d& offset, Set set) {
  set(Eigen::Vector3d::Zero());
  MeasVector r = MeasVector::Zero(3);
  JacobianMatrix H = JacobianMatrix::Zero(3, L.n());
  m.evaluate(x, 0, r, H);  // r = 0 - h(x)
  set(offset - r.head<3>());
}

void run_update(benchmark::State& state, const FilterFixture& f, const IteratedUpdate& iekf,
                const MeasurementModel* const* models, int count, const double* gates) {
  FilterState x;
  StateMatrix P(f.L.n(), f.L.n());
  std::int64_t iterations = 0, updates = 0;
  for (auto _ : state) {
    x = f.x;
    P = f.P;
    const UpdateStats st = iekf.update(x, P, models, count, gates);
    iterations += st.iterations;
    ++updates;
    benchmark::DoNotOptimize(P.data());
    benchmark::ClobberMemory();
  }
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(updates);
}

void BM_GpsUpdate(benchmark::State& state) {
  const FilterFixture f(config_with_states(kStates));
  const IteratedUpdate iekf(f.L, static_cast<int>(state.range(0)), f.cfg.filter.convergence_tol);
  GpsPositionModel pos(f.L);
  GpsVelocityModel vel(f.L, f.imu);
  const Eigen::Matrix3d C_n_e = earth::C_n_e(52.0 * M_PI / 180.0, 4.37 * M_PI / 180.0);
  const Eigen::Matrix3d R_pos = C_n_e * Eigen::Vector3d(4e-4, 4e-4, 16e-4).asDiagonal() * C_n_e.transpose();
  const Eigen::Matrix3d R_vel = 4e-4 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d a_e = Eigen::Vector3d(0.1, -0.2, 0.05);
  measure(pos, f.x, f.L, C_n_e * Eigen::Vector3d(0.03, -0.02, 0.05),
          [&](const Eigen::Vector3d& z) { pos.set(z, R_pos, 0.0); });
  measure(vel, f.x, f.L, C_n_e * Eigen::Vector3d(0.02, 0.01, -0.01),
          [&](const Eigen::Vector3d& z) { vel.set(z, R_vel, 0.0, f.cur, a_e); });
  const MeasurementModel* models[] = {&pos, &vel};
  const double gate = chi_square_quantile(f.cfg.gps.gate_probability, 3);
  const double gates[] = {gate, gate};
  run_update(state, f, iekf, models, 2, gates);
}

void BM_MagUpdate(benchmark::State& state) {
  const FilterFixture f(config_with_states(kStates));
  const IteratedUpdate iekf(f.L, 3, 0.0);
  const MagneticReference ref = runtime::magnetic_reference(f.cfg);
  const Eigen::Vector3d B_ref_e = ref.field_e_nT(earth::ecef_to_geodetic(f.x.nav.r_e_m), f.cfg.decimal_year);
  MagVectorModel mag(f.L);
  measure(mag, f.x, f.L, Eigen::Vector3d(30.0, -20.0, 40.0),
          [&](const Eigen::Vector3d& z) { mag.set(z, B_ref_e, f.cfg.mag.sigma_nT); });
  const MeasurementModel* models[] = {&mag};
  const double gates[] = {chi_square_quantile(f.cfg.mag.gate_probability, 3)};
  run_update(state, f, iekf, models, 1, gates);
}

void BM_RestorePrior(benchmark::State& state) {
  const FilterFixture f(config_with_states(kStates));
  FilterState x;
  StateMatrix P(f.L.n(), f.L.n());
  for (auto _ : state) {
    x = f.x;
    P = f.P;
    benchmark::DoNotOptimize(P.data());
    benchmark::DoNotOptimize(x);
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(BM_GpsUpdate)->Arg(3)->Arg(2)->Arg(1);
BENCHMARK(BM_MagUpdate);
BENCHMARK(BM_RestorePrior);

}  // namespace navd::bench

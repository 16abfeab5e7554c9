// The predict step per IMU sample (Navigator::predict): correcting the two
// samples of the interval, increments from rates, the covariance propagation
// and the strapdown step; and its two halves alone. Argument: active states.
// Target: <= 2 us per sample with 18 states (docs/performance.md).
#include <benchmark/benchmark.h>

#include "bench/filter_fixture.h"

namespace navd::bench {
namespace {

void BM_Predict(benchmark::State& state) {
  const FilterFixture f(config_with_states(static_cast<int>(state.range(0))));
  FilterState x = f.x;
  StateMatrix P = f.P;
  for (auto _ : state) {
    f.predict(x, P);
    benchmark::DoNotOptimize(P.data());
    benchmark::ClobberMemory();
  }
}

void BM_CovariancePropagation(benchmark::State& state) {
  const FilterFixture f(config_with_states(static_cast<int>(state.range(0))));
  StateMatrix P = f.P;
  const Eigen::Vector3d w = f.cur.w_ib_b_radps, a = f.cur.f_b_mps2;
  for (auto _ : state) {
    f.prop.propagate(P, f.x, a, w, f.dt_s, f.imu);
    benchmark::DoNotOptimize(P.data());
    benchmark::ClobberMemory();
  }
}

void BM_Mechanization(benchmark::State& state) {
  const FilterFixture f(config_with_states(static_cast<int>(state.range(0))));
  FilterState x = f.x;
  for (auto _ : state) {
    Eigen::Vector3d w0, f0, w1, f1;
    f.imu.correct(x, f.prev, f.dt_s, w0, f0);
    f.imu.correct(x, f.cur, f.dt_s, w1, f1);
    strapdown_step(x.nav, increment_from_rates(w0, f0, w1, f1, f.dt_s));
    benchmark::DoNotOptimize(x.nav);
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(BM_Predict)->Arg(15)->Arg(18)->Arg(21)->Arg(40);
BENCHMARK(BM_CovariancePropagation)->Arg(15)->Arg(18)->Arg(21)->Arg(40);
BENCHMARK(BM_Mechanization)->Arg(15)->Arg(18);

}  // namespace navd::bench

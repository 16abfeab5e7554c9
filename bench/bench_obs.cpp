// `navtool obs` on the simulated 600 s van drive at 200 Hz with 21 states
// (the 15 of the default set, the accelerometer and gyro scale factors): the
// filter run with its linearization recorded, the chunks combined per
// detected window and for the whole run, and analysed. Then the same filter
// run without the Gramian, so that the Gramian's own share shows. Target:
// under 5 s for the whole analysis (issue 13).
#include <benchmark/benchmark.h>

#include <memory>

#include "runtime/magnetic_setup.h"
#include "tools/obs/observability_run.h"
#include "tools/sim/simulator.h"

namespace navd::bench {
namespace {

struct Drive {
  sim::Simulation sim;
  NavdConfig cfg;
  runtime::RunInputs in;
  std::unique_ptr<MagneticReference> ref;
};

const Drive& drive() {
  static const Drive d = [] {
    Drive r;
    r.sim = sim::simulate(sim::load_scenario("van"), 1, 600.0);
    r.cfg = r.sim.config;
    r.cfg.filter.states.accel_scale = r.cfg.filter.states.gyro_scale = true;
    r.in = sim::run_inputs_of(r.sim);
    r.ref = std::make_unique<MagneticReference>(runtime::magnetic_reference(r.cfg.filter));
    return r;
  }();
  return d;
}

void BM_GramianVanDrive(benchmark::State& state) {
  const Drive& d = drive();
  std::size_t windows = 0;
  int n = 0;
  for (auto _ : state) {
    const obs::ObsResult r = obs::run_observability(d.cfg, d.ref.get(), d.in, obs::ObsOptions{});
    windows = r.windows.size();
    n = static_cast<int>(r.names.size());
    benchmark::DoNotOptimize(r.windows.back().info.sv.data());
  }
  state.counters["states"] = n;
  state.counters["windows"] = static_cast<double>(windows);
}
BENCHMARK(BM_GramianVanDrive)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_FilterAloneVanDrive(benchmark::State& state) {
  const Drive& d = drive();
  for (auto _ : state) {
    const runtime::FeedResult r = runtime::run_inputs(d.cfg, d.ref.get(), d.in, runtime::RunOptions{}, {});
    benchmark::DoNotOptimize(r.solutions);
  }
}
BENCHMARK(BM_FilterAloneVanDrive)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace navd::bench

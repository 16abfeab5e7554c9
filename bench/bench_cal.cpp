// Solver cost of navtool cal (docs/performance.md): the two-step
// magnetometer calibration of 100,000 samples in 3-D, and the tilt-table fit
// of 50 positions x 1000 samples from its CSV (reading, grouping, both
// models on three axes). The issue asks for under 1 s each.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "filter/rotation.h"
#include "tools/cal/mag_fit.h"
#include "tools/cal/tables.h"
#include "tools/sim/cal_sim.h"
#include "tools/sim/random.h"
#include "tools/sim/scenario.h"

namespace {

std::vector<Eigen::Vector3d> mag_samples(int n) {
  const navd::sim::MagLevels mag;
  const Eigen::Vector3d B_n(17500.0, 300.0, 45500.0);
  navd::sim::Normal rng(7, 1);
  std::vector<Eigen::Vector3d> m(static_cast<std::size_t>(n));
  for (auto& v : m) {
    const Eigen::Quaterniond q(Eigen::Vector4d(rng(1.0), rng(1.0), rng(1.0), rng(1.0)).normalized());
    v = mag.soft_iron * (q.toRotationMatrix().transpose() * B_n) + mag.hard_iron_nT +
        rng.vector3(mag.noise_nT);
  }
  return m;
}

void BM_MagCalibration3D(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> m = mag_samples(static_cast<int>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(navd::cal::fit_magnetometer(m, Eigen::Vector3d(17500.0, 300.0, 45500.0).norm()));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_MagCalibration3D)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_TiltTableFit(benchmark::State& state) {
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/navd_bench_cal_" + std::to_string(getpid());
  navd::sim::simulate_calibration("cal-tilt", 1, dir);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        navd::cal::calibrate_tilt_table(dir + "/tilt.csv", navd::sim::calibration_site()));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_TiltTableFit)->Unit(benchmark::kMillisecond);

}  // namespace

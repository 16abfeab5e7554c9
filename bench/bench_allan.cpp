// `navtool allan` on a 2-hour static recording at 200 Hz (1.44 million
// samples, the mems-static scenario), in process on the imu.csv the
// simulator wrote once into a temporary directory: reading the file, the
// overlapping Allan deviation of six axes and their fits, with a 60 s
// window. Then the analysis alone. Target (issue 10): < 10 s for the whole.
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/imu_csv.h"
#include "tools/allan/imu_allan.h"
#include "tools/sim/scenario.h"
#include "tools/sim/simulator.h"

namespace navd::bench {
namespace {

// The static recording's imu.csv, written on first use and removed at exit.
class StaticRecording {
 public:
  static const StaticRecording& get() {
    static const StaticRecording r;
    return r;
  }
  ~StaticRecording() { std::filesystem::remove_all(dir_); }
  std::string imu_csv() const { return dir_ + "/imu.csv"; }

 private:
  StaticRecording() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "navd-bench-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
    dir_ = tmpl;
    const sim::Simulation s = sim::simulate(sim::load_scenario("mems-static"), 1);
    io::write_imu_csv(imu_csv(), s.imu);
  }
  std::string dir_;
};

void BM_AllanWhole(benchmark::State& state) {
  const std::string path = StaticRecording::get().imu_csv();
  for (auto _ : state) {
    const auto imu = io::read_imu_csv(path);
    const allan::ImuAllan a = allan::analyse_imu(imu.data, {0.0, 60.0});
    benchmark::DoNotOptimize(a.axes[0].fit.white);
  }
}
BENCHMARK(BM_AllanWhole)->Unit(benchmark::kSecond)->Iterations(3);

void BM_AllanAnalysis(benchmark::State& state) {
  const auto imu = io::read_imu_csv(StaticRecording::get().imu_csv());
  for (auto _ : state) {
    const allan::ImuAllan a = allan::analyse_imu(imu.data, {0.0, 60.0});
    benchmark::DoNotOptimize(a.axes[0].fit.white);
  }
}
BENCHMARK(BM_AllanAnalysis)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
}  // namespace navd::bench

// The whole `navtool run` of the simulated 600 s van drive, in process, on
// files the simulator wrote once into a temporary directory: reading the
// config and the CSV inputs, loading the magnetic model, the filter, and
// writing the 200 Hz solution.csv. Then its parts alone. Target: < 0.4 s for
// the whole run (1500x real time). The counter realtime_x is drive seconds
// per second of run.
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <filesystem>
#include <memory>
#include <string>

#include "runtime/magnetic_setup.h"
#include "io/gps_csv.h"
#include "io/imu_csv.h"
#include "io/mag_csv.h"
#include "runtime/run_inputs.h"
#include "runtime/solution_csv.h"
#include "tools/sim/sim_writer.h"

namespace navd::bench {
namespace {

constexpr double kDriveSeconds = 600.0;

// The van drive's files, written on first use and removed at exit.
class VanDrive {
 public:
  static const VanDrive& get() {
    static const VanDrive d;
    return d;
  }
  ~VanDrive() { std::filesystem::remove_all(dir_); }
  std::string file(const char* name) const { return dir_ + "/" + name; }

 private:
  VanDrive() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "navd-bench-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory");
    dir_ = tmpl;
    sim::write_simulation(sim::simulate(sim::load_scenario("van"), 1, kDriveSeconds), dir_);
  }
  std::string dir_;
};

struct Inputs {
  NavdConfig cfg;
  runtime::RunInputs in;
};

Inputs read_inputs(const VanDrive& d) {
  Inputs r{load_config(d.file("navd.toml")), {}};
  r.in.imu = io::read_imu_csv(d.file("imu.csv")).data;
  r.in.gps = io::read_gps_csv(d.file("gps.csv")).data;
  r.in.mag = io::read_mag_csv(d.file("mag.csv")).data;
  return r;
}

void set_realtime(benchmark::State& state) {
  state.counters["realtime_x"] =
      benchmark::Counter(kDriveSeconds * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// What `navtool run --config navd.toml --imu imu.csv --gps gps.csv --mag
// mag.csv --out solution.csv` does, without its progress bar and messages.
void BM_NavtoolRun(benchmark::State& state) {
  const VanDrive& d = VanDrive::get();
  for (auto _ : state) {
    const Inputs r = read_inputs(d);
    const MagneticReference ref = runtime::magnetic_reference(r.cfg.filter);
    runtime::SolutionCsvWriter out(d.file("solution.csv"), StateLayout(r.cfg.filter.states),
                                r.cfg.output.covariance, "bench");
    runtime::FeedSinks sinks;
    sinks.solution = [&](const Solution& s) { out.write(s); };
    const runtime::FeedResult res = runtime::run_inputs(r.cfg, &ref, r.in, {}, sinks);
    out.close();
    benchmark::DoNotOptimize(res.solutions);
  }
  set_realtime(state);
}

void BM_ReadInputs(benchmark::State& state) {
  const VanDrive& d = VanDrive::get();
  for (auto _ : state) {
    const Inputs r = read_inputs(d);
    benchmark::DoNotOptimize(r.in.imu.data());
  }
}

void BM_LoadMagneticModel(benchmark::State& state) {
  const NavdConfig cfg = load_config(VanDrive::get().file("navd.toml"));
  for (auto _ : state) {
    const MagneticReference ref = runtime::magnetic_reference(cfg.filter);
    benchmark::DoNotOptimize(&ref);
  }
}

// The filter over the drive in memory, solutions taken at 200 Hz but not written.
void BM_FilterOnly(benchmark::State& state) {
  const Inputs r = read_inputs(VanDrive::get());
  const MagneticReference ref = runtime::magnetic_reference(r.cfg.filter);
  std::size_t solutions = 0;
  for (auto _ : state) {
    const runtime::FeedResult res = runtime::run_inputs(r.cfg, &ref, r.in, {}, {});
    solutions = res.solutions;
  }
  state.counters["solutions"] = static_cast<double>(solutions);
  set_realtime(state);
}

// Writing the drive's 120 000 solution rows: the solutions of 10 s of the
// drive, recorded once, written over and over (the cost per row depends on
// the values' digits, not on their time).
void BM_WriteSolution(benchmark::State& state) {
  const VanDrive& d = VanDrive::get();
  const Inputs r = read_inputs(d);
  const MagneticReference ref = runtime::magnetic_reference(r.cfg.filter);
  constexpr std::size_t kKept = 2000;
  const std::size_t rows = static_cast<std::size_t>(kDriveSeconds * r.cfg.filter.filter.output_rate_hz);
  std::vector<Solution> kept;
  kept.reserve(kKept);
  runtime::FeedSinks sinks;
  sinks.solution = [&](const Solution& s) {
    if (kept.size() < kKept && s.t_ns > s_to_ns(120.0)) kept.push_back(s);
  };
  runtime::run_inputs(r.cfg, &ref, r.in, {}, sinks);
  const StateLayout L(r.cfg.filter.states);
  for (auto _ : state) {
    runtime::SolutionCsvWriter out(d.file("solution.csv"), L, r.cfg.output.covariance, "bench");
    for (std::size_t i = 0; i < rows; ++i) out.write(kept[i % kept.size()]);
    out.close();
  }
  state.counters["rows"] = static_cast<double>(rows);
}

}  // namespace

BENCHMARK(BM_NavtoolRun)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadInputs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadMagneticModel)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FilterOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteSolution)->Unit(benchmark::kMillisecond);

}  // namespace navd::bench

#include "tests/accuracy/drive.h"

#include <algorithm>
#include <memory>

#include "runtime/magnetic_setup.h"
#include "runtime/solution_csv.h"
#include "tools/sim/sim_writer.h"

namespace navd::test {

Drive run_drive(const sim::Simulation& sim, const NavdConfig& cfg, double from_s, const DriveInputs& in) {
  runtime::RunInputs inputs;
  inputs.imu = sim.imu;
  if (in.gps) inputs.gps = sim.gps;
  if (in.mag) inputs.mag = sim.mag;
  return run_inputs(inputs, cfg, sim::truth_table(sim.truth), from_s, in.until_s);
}

Drive run_inputs(const runtime::RunInputs& inputs, const NavdConfig& cfg, const io::NavTable& truth,
                 double from_s, double until_s) {
  std::unique_ptr<MagneticReference> ref;
  if (cfg.filter.mag.mode != MagMode::Off)
    ref = std::make_unique<MagneticReference>(runtime::magnetic_reference(cfg.filter));
  runtime::SolutionTable table(StateLayout(cfg.filter.states), cfg.output.covariance);
  runtime::RunOptions opt;
  opt.until_s = until_s;
  runtime::FeedSinks sinks;
  sinks.solution = [&](const Solution& s) { table.add(s); };
  Drive d;
  d.run = runtime::run_inputs(cfg, ref.get(), inputs, opt, sinks);
  d.solution = table.table();
  d.eval = post::evaluate(truth, d.solution, from_s);
  return d;
}

const sim::SensorTruth& sensor_truth_at(const sim::Simulation& sim, double t_s) {
  const std::int64_t t = s_to_ns(t_s);
  const auto it = std::min_element(sim.sensor_truth.begin(), sim.sensor_truth.end(),
                                   [t](const auto& a, const auto& b) {
                                     return std::llabs(a.t_ns - t) < std::llabs(b.t_ns - t);
                                   });
  return *it;
}

}  // namespace navd::test

// navtool obs: the observability Gramian (paper, section 4, equation 4) of
// the filter's own linearization over a run, by window (docs/observability.md).
#include <cstdint>
#include <iostream>
#include <memory>
#include <sstream>

#include "tools/navtool/commands.h"
#include "tools/navtool/run_input_args.h"
#include "tools/obs/obs_plot.h"
#include "tools/obs/obs_report.h"
#include "tools/obs/observability_run.h"
#include "tools/sim/simulator.h"

namespace navd::tool {
namespace {

struct ObsArgs {
  InputArgs input;
  std::string scenario, states, plot_dir;
  std::uint64_t seed = 1;
  double duration_s = 0.0;
  bool no_constraints = false, no_gps_velocity = false;
  obs::ObsOptions opt;
};

// The optional states of --states, by their [states] key names.
void add_states(StateSelection& s, const std::string& list) {
  std::stringstream in(list);
  for (std::string k; std::getline(in, k, ',');) {
    bool* flag = k == "accel_bias" ? &s.accel_bias : k == "gyro_bias" ? &s.gyro_bias
                 : k == "accel_scale" ? &s.accel_scale : k == "accel_nonorth" ? &s.accel_nonorth
                 : k == "gyro_scale" ? &s.gyro_scale : k == "gyro_misalign" ? &s.gyro_misalign
                 : k == "accel_temp" ? &s.accel_temp : k == "mag_bias" ? &s.mag_bias
                 : k == "lever_arm" ? &s.lever_arm : k == "gps_time_offset" ? &s.gps_time_offset
                 : k == "mount" ? &s.mount : nullptr;
    if (!flag) throw CLI::ValidationError("--states", "unknown state block '" + k + "' (the [states] keys)");
    *flag = true;
  }
}

int obs_run(const ObsArgs& a) {
  StateSelection check;
  add_states(check, a.states);  // before a simulation is spent on a typo
  LoadedRun run;
  if (!a.scenario.empty()) {
    if (!a.input.imu.empty() || !a.input.log.empty())
      throw CLI::ValidationError("--scenario", "replaces --imu, --gps, --mag and --log");
    const sim::Simulation s = sim::simulate(sim::load_scenario(a.scenario), a.seed, a.duration_s);
    std::cerr << sim::summary(s) << "\n";
    run.cfg = a.input.config.empty() ? s.config : load_config(a.input.config);
    run.in = sim::run_inputs_of(s);
  } else {
    run = load_run(a.input, "navtool obs");
  }
  add_states(run.cfg.filter.states, a.states);
  if (a.no_constraints) {
    ConstraintConfig& c = run.cfg.filter.constraints;
    c.zupt = c.zaru = c.nhc = false;
  }
  if (a.no_gps_velocity) run.cfg.filter.gps.fuse_velocity = false;
  const std::unique_ptr<MagneticReference> ref = magnetic_reference_for(run.cfg, run.in, "navtool obs");
  const obs::ObsResult r = obs::run_observability(run.cfg, ref.get(), run.in, a.opt);
  std::cout << obs::report_text(r, a.opt);
  if (!a.plot_dir.empty()) obs::plot_singular_values(r, a.plot_dir);
  return 0;
}

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "obs", "Observability Gramian of the filter's linearization over a run, by window (docs/observability.md)");
  auto a = std::make_shared<ObsArgs>();
  add_input_options(sub, a->input);
  sub->add_option("--scenario", a->scenario, "simulate this scenario (as navtool sim) instead of reading files");
  sub->add_option("--seed", a->seed, "with --scenario: the random seed")->capture_default_str();
  sub->add_option("--duration", a->duration_s, "with --scenario: simulated time in s (default: the scenario's)");
  sub->add_option("--states", a->states,
                  "optional states to add, comma-separated [states] keys (e.g. accel_scale,gyro_misalign)");
  sub->add_flag("--no-mag", a->opt.mag_alignment_only,
                "without the magnetometer: it aligns the heading (a filter at rest needs it) and is not fused after");
  sub->add_option("--from", a->opt.from_s, "one window from this time (s) instead of the detected windows");
  sub->add_option("--to", a->opt.to_s, "one window up to this time (s)");
  sub->add_option("--chunk", a->opt.chunk_s, "longest transition product (s): the windows' granularity")
      ->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_option("--tol", a->opt.rel_tol, "plain form's rank tolerance, relative to the Gramian's trace")
      ->capture_default_str()->check(CLI::Range(1e-15, 0.5));
  sub->add_option("--info-tol", a->opt.info_tol,
                  "info form's rank tolerance: information relative to the prior's (1: as much as the prior)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  sub->add_flag("--no-constraints", a->no_constraints,
                "no ZUPT, ZARU or non-holonomic constraint: GPS (and magnetometer) only, as the paper's analysis");
  sub->add_flag("--no-gps-velocity", a->no_gps_velocity, "fuse the GPS position only");
  sub->add_option("--plot", a->plot_dir, "write DIR/obs_singular_values.png");
  set_action(sub, [a] { return obs_run(*a); });
});

}  // namespace
}  // namespace navd::tool

// navtool run: the filter forward over recorded files.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "runtime/nis_log.h"
#include "runtime/run_inputs.h"
#include "runtime/solution_csv.h"
#include "runtime/time_offset.h"
#include "tools/navtool/commands.h"
#include "tools/navtool/run_input_args.h"

namespace navd::tool {
namespace {

struct RunArgs {
  InputArgs input;
  std::string out;
  double until_s = std::numeric_limits<double>::infinity();
};

void print_progress(double f) {
  std::fprintf(stderr, "\r[%-50s] %3d%%", std::string(static_cast<int>(f * 50), '#').c_str(),
               static_cast<int>(f * 100));
  if (f >= 1.0) std::fputc('\n', stderr);
}

int run(const RunArgs& a) {
  LoadedRun loaded = load_run(a.input, "navtool run");
  NavdConfig& cfg = loaded.cfg;
  const runtime::RunInputs& in = loaded.in;
  std::fputs(runtime::start_time_offset_from_recording(cfg, in).c_str(), stderr);
  const std::unique_ptr<MagneticReference> ref = magnetic_reference_for(cfg, in, "navtool run");

  const StateLayout layout(cfg.filter.states);
  runtime::SolutionCsvWriter out(a.out, layout, cfg.output.covariance,
                              runtime::solution_comment(a.input.config.empty() ? cfg.source : a.input.config, a.input.log));
  std::unique_ptr<runtime::NisLogWriter> nis;
  if (!cfg.output.nis_log.empty()) nis = std::make_unique<runtime::NisLogWriter>(cfg.output.nis_log);
  runtime::RunOptions opt;
  opt.until_s = a.until_s;
  if (isatty(STDERR_FILENO)) opt.progress = print_progress;
  runtime::FeedSinks sinks;
  Solution last;
  sinks.solution = [&](const Solution& s) {
    out.write(s);
    last = s;
  };
  if (nis)
    sinks.update = [&](const UpdateRecord& u) { nis->write(u); };
  const runtime::FeedResult r = runtime::run_inputs(cfg, ref.get(), in, opt, sinks);
  out.close();
  std::cerr << runtime::run_summary(r) << "\n";
  if (r.solutions > 0 && layout.has(Block::GpsTimeOffset))
    std::fprintf(stderr, "gps time offset: %.4f s, sigma %.4f s (at the end)\n", last.estimate.gps_time_offset_s,
                 last.sigma(layout.at(Block::GpsTimeOffset)));
  return r.solutions > 0 ? 0 : 3;
}

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand("run", "Run the filter forward over recorded files and write solution.csv");
  auto a = std::make_shared<RunArgs>();
  add_input_options(sub, a->input);
  sub->add_option("--out", a->out, "solution.csv to write")->required();
  sub->add_option("--until", a->until_s, "ignore inputs after this time (s)");
  set_action(sub, [a] { return run(*a); });
});

}  // namespace
}  // namespace navd::tool

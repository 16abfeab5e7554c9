// navd: the navigation daemon. Live on the vehicle's devices, or replaying a
// navlog recording (docs/daemon.md).
#include <exception>
#include <iostream>
#include <memory>

#include "config/config_loader.h"
#include "daemon/live.h"
#include "daemon/options.h"
#include "daemon/replay.h"
#include "daemon/solution_writer.h"
#include "runtime/magnetic_setup.h"
#include "runtime/solution_csv.h"
#include "runtime/time_offset.h"

namespace navd::daemon {
namespace {

// A few milliseconds of the replay's solutions, about 1 MiB.
constexpr std::size_t kQueuedSolutions = 512;

int check_config(const std::string& file) {
  load_config(file);
  std::cout << file << ": ok\n";
  return 0;
}

int replay(const DaemonOptions& o) {
  NavdConfig cfg = load_config(o.config);
  const runtime::LogInputs log = runtime::read_log_inputs(cfg, o.replay);
  cfg = runtime::config_for_decoded(cfg, log.calibration);
  std::cerr << log.summary << runtime::start_time_offset_from_recording(cfg, log.inputs);
  for (const std::string& w : log.warnings) std::cerr << "navd: " << o.replay << ": " << w << "\n";
  std::unique_ptr<MagneticReference> ref;
  if (cfg.filter.mag.mode != MagMode::Off)
    ref = std::make_unique<MagneticReference>(runtime::magnetic_reference(cfg.filter));
  std::unique_ptr<SolutionWriter> out;
  runtime::FeedSinks sinks;
  if (!o.output.empty()) {
    out = std::make_unique<SolutionWriter>(
        std::make_unique<runtime::SolutionCsvWriter>(o.output, StateLayout(cfg.filter.states), cfg.output.covariance,
                                                     runtime::solution_comment(o.config, o.replay)),
        kQueuedSolutions);
    sinks.solution = [&out](const Solution& s) { out->write(s); };
  }
  const ReplayResult r = replay_log(cfg, ref.get(), log, QueueSizes{}, std::move(sinks));
  if (out) out->close();
  std::cerr << runtime::run_summary(r.feed) << "\n";
  return r.feed.solutions > 0 ? 0 : 3;
}

}  // namespace
}  // namespace navd::daemon

int main(int argc, char** argv) {
  navd::daemon::DaemonOptions opt;
  int code = 0;
  if (!navd::daemon::parse_options(argc, argv, opt, code)) return code;
  try {
    if (!opt.check_config.empty()) return navd::daemon::check_config(opt.check_config);
    if (!opt.replay.empty()) return navd::daemon::replay(opt);
    return navd::daemon::run_live(navd::load_config(opt.config), opt.config);
  } catch (const std::exception& e) {
    std::cerr << "navd: " << e.what() << "\n";
    return 1;
  }
}

// navtool run: the filter forward over recorded files.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "io/input_format.h"
#include "io/mag_csv.h"
#include "runtime/log_inputs.h"
#include "runtime/magnetic_setup.h"
#include "runtime/nis_log.h"
#include "runtime/run_inputs.h"
#include "runtime/solution_csv.h"
#include "tools/cal/mag_cal_file.h"
#include "tools/navtool/commands.h"

namespace navd::tool {
namespace {

struct RunArgs {
  std::string config, imu, gps, mag, log, out, mag_cal, format = "csv";
  double until_s = std::numeric_limits<double>::infinity();
};

void print_progress(double f) {
  std::fprintf(stderr, "\r[%-50s] %3d%%", std::string(static_cast<int>(f * 50), '#').c_str(),
               static_cast<int>(f * 100));
  if (f >= 1.0) std::fputc('\n', stderr);
}

// The CSV (or KF-GINS) files.
runtime::RunInputs read_files(const RunArgs& a) {
  if (a.imu.empty() || a.gps.empty())
    throw CLI::ValidationError("--imu and --gps", "are required without --log");
  const io::InputFormat format = io::parse_input_format(a.format);
  runtime::RunInputs in;
  auto imu = io::read_imu(a.imu, format);
  auto gps = io::read_gps(a.gps, format);
  in.imu = std::move(imu.data);
  in.gps = std::move(gps.data);
  std::cerr << imu.report.summary() << "\n" << gps.report.summary() << "\n";
  if (!a.mag.empty()) {
    auto mag = io::read_mag_csv(a.mag);
    in.mag = std::move(mag.data);
    std::cerr << mag.report.summary() << "\n";
  }
  return in;
}

// The navlog, through the drivers' decoders; the config defaults to the one
// recorded in its header.
runtime::RunInputs read_log(const RunArgs& a, NavdConfig& cfg) {
  if (!a.imu.empty() || !a.gps.empty() || !a.mag.empty())
    throw CLI::ValidationError("--log", "replaces --imu, --gps and --mag");
  runtime::LogInputs log = runtime::read_log_inputs(cfg, a.log);
  std::cerr << log.summary;
  for (const std::string& w : log.warnings) std::cerr << "navtool run: " << a.log << ": " << w << "\n";
  cfg = runtime::config_for_decoded(cfg, log.calibration);
  return std::move(log.inputs);
}

int run(const RunArgs& a) {
  NavdConfig cfg = !a.config.empty() ? load_config(a.config)
                   : !a.log.empty()  ? runtime::config_from_log(a.log)
                                     : throw CLI::ValidationError("--config", "is required without --log");
  const runtime::RunInputs in = a.log.empty() ? read_files(a) : read_log(a, cfg);
  if (!a.mag_cal.empty()) {
    const cal::MagCalibration m = cal::read_mag_calibration(a.mag_cal);
    cfg.filter.mag.hard_iron_nT = m.hard_iron_nT;
    cfg.filter.mag.soft_iron = m.soft_iron;
  }
  std::unique_ptr<MagneticReference> ref;
  if (cfg.filter.mag.mode != MagMode::Off) {
    if (in.mag.empty())
      std::cerr << "navtool run: no magnetometer data (--mag): the magnetometer is not used\n";
    ref = std::make_unique<MagneticReference>(runtime::magnetic_reference(cfg.filter));
  }

  const StateLayout layout(cfg.filter.states);
  runtime::SolutionCsvWriter out(a.out, layout, cfg.output.covariance,
                              runtime::solution_comment(a.config.empty() ? cfg.source : a.config, a.log));
  std::unique_ptr<runtime::NisLogWriter> nis;
  if (!cfg.output.nis_log.empty()) nis = std::make_unique<runtime::NisLogWriter>(cfg.output.nis_log);
  runtime::RunOptions opt;
  opt.until_s = a.until_s;
  if (isatty(STDERR_FILENO)) opt.progress = print_progress;
  runtime::FeedSinks sinks;
  sinks.solution = [&](const Solution& s) { out.write(s); };
  if (nis)
    sinks.update = [&](const UpdateRecord& u) { nis->write(u); };
  const runtime::FeedResult r = runtime::run_inputs(cfg, ref.get(), in, opt, sinks);
  out.close();
  std::cerr << runtime::run_summary(r) << "\n";
  return r.solutions > 0 ? 0 : 3;
}

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* sub = app.add_subcommand("run", "Run the filter forward over recorded files and write solution.csv");
  auto a = std::make_shared<RunArgs>();
  sub->add_option("--config", a->config, "navd.toml (with --log: default, the one recorded in it)");
  sub->add_option("--imu", a->imu, "imu.csv (or the KF-GINS IMU file)");
  sub->add_option("--gps", a->gps, "gps.csv (or the KF-GINS GNSS file)");
  sub->add_option("--mag", a->mag, "mag.csv");
  sub->add_option("--mag-cal", a->mag_cal, "magnetometer calibration of navtool cal mag: replaces [mag] hard_iron_nT and soft_iron");
  sub->add_option("--log", a->log, "raw.navlog: decode the recording instead of CSV files");
  sub->add_option("--out", a->out, "solution.csv to write")->required();
  sub->add_option("--format", a->format, "input format: csv or kf-gins");
  sub->add_option("--until", a->until_s, "ignore inputs after this time (s)");
  set_action(sub, [a] { return run(*a); });
});

}  // namespace
}  // namespace navd::tool

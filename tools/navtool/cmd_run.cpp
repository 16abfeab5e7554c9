// navtool run: the filter forward over recorded files.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "io/generic_imu.h"
#include "io/input_format.h"
#include "io/mag_csv.h"
#include "io/rtklib_pos.h"
#include "runtime/gps_capture.h"
#include "runtime/log_inputs.h"
#include "runtime/magnetic_setup.h"
#include "runtime/nis_log.h"
#include "runtime/run_inputs.h"
#include "runtime/solution_csv.h"
#include "runtime/time_offset.h"
#include "tools/cal/mag_cal_file.h"
#include "tools/navtool/commands.h"

namespace navd::tool {
namespace {

struct RunArgs {
  std::string config, imu, gps, mag, log, out, mag_cal, format = "csv", imu_format, gps_format, imu_map;
  double until_s = std::numeric_limits<double>::infinity();
  bool estimate_time_offset = false;
};

void print_progress(double f) {
  std::fprintf(stderr, "\r[%-50s] %3d%%", std::string(static_cast<int>(f * 50), '#').c_str(),
               static_cast<int>(f * 100));
  if (f >= 1.0) std::fputc('\n', stderr);
}

io::ReadResult<std::vector<ImuSample>> read_imu_file(const RunArgs& a) {
  const std::string f = a.imu_format.empty() ? a.format : a.imu_format;
  if (!a.imu_map.empty() && f != "generic")
    throw CLI::ValidationError("--imu-map", "goes with --imu-format generic");
  if (f != "generic") return io::read_imu(a.imu, io::parse_input_format(f));
  if (a.imu_map.empty()) throw CLI::ValidationError("--imu-format generic", "needs --imu-map");
  io::GenericImuResult r = io::read_generic_imu(a.imu, io::parse_generic_imu_map(a.imu_map));
  if (r.clock)
    std::fprintf(stderr, "%s: tick mapped to GPS time through the time tags: %.9f s per tick, "
                 "logger latency removed %.3f s median, %.3f s at most\n",
                 a.imu.c_str(), r.clock->scale_s_per_tick, r.clock->latency_median_s, r.clock->latency_max_s);
  return std::move(r.samples);
}

std::vector<GpsSample> read_gps_file(const RunArgs& a, const NavdConfig& cfg) {
  const std::string f = a.gps_format.empty() ? a.format : a.gps_format;
  if (f == "raw") {
    runtime::GpsCapture c = runtime::read_gps_capture(a.gps, cfg.devices.gps);
    std::cerr << c.summary << "\n";
    return std::move(c.samples);
  }
  auto gps = f == "rtklib-pos" ? io::read_rtklib_pos(a.gps) : io::read_gps(a.gps, io::parse_input_format(f));
  std::cerr << gps.report.summary() << "\n";
  return std::move(gps.data);
}

// The CSV (or KF-GINS, generic IMU, RTKLIB, raw receiver) files.
runtime::RunInputs read_files(const RunArgs& a, const NavdConfig& cfg) {
  if (a.imu.empty() || a.gps.empty())
    throw CLI::ValidationError("--imu and --gps", "are required without --log");
  runtime::RunInputs in;
  auto imu = read_imu_file(a);
  in.imu = std::move(imu.data);
  std::cerr << imu.report.summary() << "\n";
  in.gps = read_gps_file(a, cfg);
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
  const runtime::RunInputs in = a.log.empty() ? read_files(a, cfg) : read_log(a, cfg);
  if (!a.mag_cal.empty()) {
    const cal::MagCalibration m = cal::read_mag_calibration(a.mag_cal);
    cfg.filter.mag.hard_iron_nT = m.hard_iron_nT;
    cfg.filter.mag.soft_iron = m.soft_iron;
  }
  if (a.estimate_time_offset) {
    const runtime::TimeOffsetEstimate e = runtime::estimate_time_offset(in.imu, in.gps);
    if (e.found) {
      std::fprintf(stderr, "time offset from the gyro and the GNSS course: %.4f s, sigma %.4f s (correlation %.2f, "
                   "%d course rates); gps.time_offset_s set to it\n", e.offset_s, e.sigma_s, e.correlation, e.fixes);
      cfg.filter.gps.time_offset_s = e.offset_s;
    } else {
      std::fprintf(stderr, "time offset: not found (%d course rates while moving, best correlation %.2f); "
                   "gps.time_offset_s stays %.4f s\n", e.fixes, e.correlation, cfg.filter.gps.time_offset_s);
    }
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
  sub->add_option("--config", a->config, "navd.toml (with --log: default, the one recorded in it)");
  sub->add_option("--imu", a->imu, "imu.csv (or the KF-GINS IMU file)");
  sub->add_option("--gps", a->gps, "gps.csv (or the KF-GINS GNSS file)");
  sub->add_option("--mag", a->mag, "mag.csv");
  sub->add_option("--mag-cal", a->mag_cal, "magnetometer calibration of navtool cal mag: replaces [mag] hard_iron_nT and soft_iron");
  sub->add_option("--log", a->log, "raw.navlog: decode the recording instead of CSV files");
  sub->add_option("--out", a->out, "solution.csv to write")->required();
  sub->add_option("--format", a->format, "input format of both files: csv or kf-gins");
  sub->add_option("--imu-format", a->imu_format, "IMU file format: csv, kf-gins or generic (default: --format)");
  sub->add_option("--imu-map", a->imu_map,
                  "generic IMU: 'columns=ax,ay,az,gx,gy,gz,tick; accel=g; gyro=deg/s; axes=x,-y,-z; tag=FILE' "
                  "(docs/formats.md)");
  sub->add_option("--gps-format", a->gps_format,
                  "GPS file format: csv, kf-gins, rtklib-pos or raw (a receiver capture: NMEA, UBX, "
                  "NovAtel, through navd's decoder) (default: --format)");
  sub->add_option("--until", a->until_s, "ignore inputs after this time (s)");
  sub->add_flag("--estimate-time-offset", a->estimate_time_offset,
                "estimate the GPS time offset from the gyro and the GNSS course first (docs/filter.md)");
  set_action(sub, [a] { return run(*a); });
});

}  // namespace
}  // namespace navd::tool

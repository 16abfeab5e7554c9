#include "tools/navtool/run_input_args.h"

#include <cstdio>
#include <iostream>

#include "io/generic_imu.h"
#include "io/input_format.h"
#include "io/mag_csv.h"
#include "io/rtklib_pos.h"
#include "runtime/gps_capture.h"
#include "runtime/log_inputs.h"
#include "runtime/magnetic_setup.h"
#include "tools/cal/mag_cal_file.h"

namespace navd::tool {
namespace {

io::ReadResult<std::vector<ImuSample>> read_imu_file(const InputArgs& a) {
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

std::vector<GpsSample> read_gps_file(const InputArgs& a, const NavdConfig& cfg) {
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
runtime::RunInputs read_files(const InputArgs& a, const NavdConfig& cfg) {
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
runtime::RunInputs read_log(const InputArgs& a, NavdConfig& cfg, const char* cmd) {
  if (!a.imu.empty() || !a.gps.empty() || !a.mag.empty())
    throw CLI::ValidationError("--log", "replaces --imu, --gps and --mag");
  runtime::LogInputs log = runtime::read_log_inputs(cfg, a.log);
  std::cerr << log.summary;
  for (const std::string& w : log.warnings) std::cerr << cmd << ": " << a.log << ": " << w << "\n";
  cfg = runtime::config_for_decoded(cfg, log.calibration);
  return std::move(log.inputs);
}

}  // namespace

void add_input_options(CLI::App* sub, InputArgs& a) {
  sub->add_option("--config", a.config, "navd.toml (with --log: default, the one recorded in it)");
  sub->add_option("--imu", a.imu, "imu.csv (or the KF-GINS IMU file)");
  sub->add_option("--gps", a.gps, "gps.csv (or the KF-GINS GNSS file)");
  sub->add_option("--mag", a.mag, "mag.csv");
  sub->add_option("--mag-cal", a.mag_cal, "magnetometer calibration of navtool cal mag: replaces [mag] hard_iron_nT and soft_iron");
  sub->add_option("--log", a.log, "raw.navlog: decode the recording instead of CSV files");
  sub->add_option("--format", a.format, "input format of both files: csv or kf-gins");
  sub->add_option("--imu-format", a.imu_format, "IMU file format: csv, kf-gins or generic (default: --format)");
  sub->add_option("--imu-map", a.imu_map,
                  "generic IMU: 'columns=ax,ay,az,gx,gy,gz,tick; accel=g; gyro=deg/s; axes=x,-y,-z; tag=FILE' "
                  "(docs/formats.md)");
  sub->add_option("--gps-format", a.gps_format,
                  "GPS file format: csv, kf-gins, rtklib-pos or raw (a receiver capture: NMEA, UBX, "
                  "NovAtel, through navd's decoder) (default: --format)");
}

LoadedRun load_run(const InputArgs& a, const char* cmd) {
  LoadedRun r;
  r.cfg = !a.config.empty() ? load_config(a.config)
          : !a.log.empty()  ? runtime::config_from_log(a.log)
                            : throw CLI::ValidationError("--config", "is required without --log");
  r.in = a.log.empty() ? read_files(a, r.cfg) : read_log(a, r.cfg, cmd);
  if (!a.mag_cal.empty()) {
    const cal::MagCalibration m = cal::read_mag_calibration(a.mag_cal);
    r.cfg.filter.mag.hard_iron_nT = m.hard_iron_nT;
    r.cfg.filter.mag.soft_iron = m.soft_iron;
  }
  return r;
}

std::unique_ptr<MagneticReference> magnetic_reference_for(const NavdConfig& cfg, const runtime::RunInputs& in,
                                                          const char* cmd) {
  if (cfg.filter.mag.mode == MagMode::Off) return nullptr;
  if (in.mag.empty()) std::cerr << cmd << ": no magnetometer data (--mag): the magnetometer is not used\n";
  return std::make_unique<MagneticReference>(runtime::magnetic_reference(cfg.filter));
}

}  // namespace navd::tool

// The recorded inputs of a filter run as `navtool run` takes them (CSV,
// KF-GINS, generic IMU, RTKLIB or receiver-capture files, or a navlog through
// the drivers), with their options, shared by the commands that run the
// filter over a recording (run, obs).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "config/config_loader.h"
#include "filter/magnetic_field.h"
#include "runtime/run_inputs.h"

namespace navd::tool {

struct InputArgs {
  std::string config, imu, gps, mag, log, mag_cal, format = "csv", imu_format, gps_format, imu_map;
};

/// Adds --config, --imu, --gps, --mag, --mag-cal, --log and the format options.
void add_input_options(CLI::App* sub, InputArgs& a);

struct LoadedRun {
  NavdConfig cfg;
  runtime::RunInputs in;
};

/// Loads the config (with --log: default, the recording's own), the inputs
/// and the magnetometer calibration; prints the readers' summaries on stderr
/// prefixed by cmd. Throws CLI::ValidationError for a bad combination of
/// options, and the readers' errors.
LoadedRun load_run(const InputArgs& a, const char* cmd);

/// The magnetic reference of the config (null when the magnetometer is off),
/// after a warning when the magnetometer is on but there is no data for it.
std::unique_ptr<MagneticReference> magnetic_reference_for(const NavdConfig& cfg, const runtime::RunInputs& in,
                                                          const char* cmd);

}  // namespace navd::tool

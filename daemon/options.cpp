#include "daemon/options.h"

#include <CLI/CLI.hpp>

namespace navd::daemon {

bool parse_options(int argc, char** argv, DaemonOptions& o, int& exit_code) {
  CLI::App app{"navd: the navigation daemon (IMU, GPS and magnetometer fused by an IEKF)"};
  app.set_version_flag("--version", NAVD_VERSION);
  app.add_option("--config", o.config, "the configuration (TOML)")->capture_default_str();
  app.add_option("--check-config", o.check_config,
                 "validate a configuration without opening any device; exit 1 naming file, line and key");
  auto* replay = app.add_option("--replay", o.replay, "process a navlog recording as fast as possible");
  app.add_option("--output", o.output, "with --replay: the solution.csv to write")->needs(replay);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    exit_code = app.exit(e);
    return false;
  }
  return true;
}

}  // namespace navd::daemon

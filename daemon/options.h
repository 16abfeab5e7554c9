// navd's command line: what to run (live, fast replay of a navlog, or only a
// config check) and with which config.
#pragma once

#include <string>

namespace navd::daemon {

struct DaemonOptions {
  std::string config = "/etc/navd/navd.toml";
  std::string check_config;  // validate this file and exit
  std::string replay;        // a navlog to process as fast as possible
  std::string output;        // with replay: solution.csv to write
};

/// Parses argv; on --help, --version or a usage error prints to the terminal
/// and returns false with `exit_code` set.
bool parse_options(int argc, char** argv, DaemonOptions& o, int& exit_code);

}  // namespace navd::daemon

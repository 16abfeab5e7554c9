// The TOML config file (schema: docs/config.md) to navd's configuration.
// Keys name their units (deg, deg/h, mg, ...); the loader converts them to the
// SI members of FilterConfig. Strict: unknown sections and keys, wrong types
// and out-of-range values are errors naming the file, the line and the key.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "config/daemon_config.h"
#include "config/devices.h"
#include "config/udp_output.h"
#include "filter/filter_config.h"

namespace navd {

/// What navd writes besides the solution, from [output].
struct OutputConfig {
  bool covariance = false;  // add position/velocity/attitude covariance to solution.csv
  std::string nis_log;      // per-update normalised innovations file; empty: none
  UdpOutputConfig udp;      // [output.udp]
};

/// What reprocessing a whole recording (navtool run, navd --replay) may
/// take from the recording itself before the filter runs.
struct ReprocessConfig {
  bool time_offset_search = true;  // the recording's offset starts the gps_time_offset state, or corrects time_offset_s
};

struct NavdConfig {
  FilterConfig filter;
  OutputConfig output;
  ReprocessConfig reprocess;
  DevicesConfig devices;
  DaemonConfig daemon;  // navd's threads, recording, state file, log
  std::string source;  // the file (or name) the config was read from; empty for defaults
};

/// A config the user must fix: what() is "FILE:LINE: KEY: why" (LINE omitted
/// when unknown, e.g. an unreadable file).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& key, const std::string& why);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 1-based; 0 when not tied to a line
  const std::string& key() const { return key_; }  // full dotted key, e.g. "imu.rate_hz"

 private:
  std::string file_;
  int line_;
  std::string key_;
};

/// The largest config file read (the reference navd.toml is 15 KiB): a
/// larger one is refused before it is parsed, so memory stays bounded.
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;

/// Reads and parses the config file at `path`; throws ConfigError (also for
/// a file above kMaxConfigBytes).
NavdConfig load_config(const std::string& path);

/// Parses TOML text; `source_name` names it in errors and becomes
/// NavdConfig::source. Missing keys take their defaults. Throws ConfigError.
NavdConfig parse_config(std::string_view toml_text, const std::string& source_name);

/// The config as TOML, every key in docs/config.md order and units, with a
/// comment each; absent optional keys are written commented out.
/// Doubles are written in the shortest form that reads back as the same value:
/// parse_config(to_toml(c)) reproduces exactly every member of a config read
/// from a file, except rotations, which pass through roll/pitch/yaw (to ~1e-15).
/// A member set in SI to a value that no file value converts to exactly comes
/// back within one ulp.
std::string to_toml(const NavdConfig& config);

}  // namespace navd

// What the daemon itself is told, beside the filter, the devices and the
// outputs (docs/config.md): real-time settings per thread ([threads.*]),
// the recorder ([recording]), the warm-start state file ([state]) and the
// log level ([log]). navtool ignores them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace navd {

/// One thread's scheduling: SCHED_FIFO at `priority` (1..99; 0: the normal
/// time-sharing policy) and the CPUs it may run on (empty: any).
struct ThreadSettings {
  int priority = 0;
  std::vector<int> cpus;
};

struct ThreadsConfig {
  bool mlockall = false;  // lock every page of the process into RAM (mlockall(2))
  ThreadSettings filter, imu, gps, mag, recorder;
};

struct RecordingConfig {
  bool enabled = false;
  std::string directory = "/var/log/navd/recordings";
  double flush_interval_s = 1.0;                     // buffered records reach the file at least this often
  std::int64_t max_file_bytes = 256ll << 20;          // rotate at this size
  double max_file_s = 3600.0;                         // and at this age
  std::int64_t min_free_bytes = 64ll << 20;           // stop recording below this free space
  std::int64_t queue_bytes = 1ll << 20;               // per driver thread's record queue
};

struct StateFileConfig {
  std::string file = "/var/lib/navd/sensor_errors.state";  // empty: no warm start
  double save_interval_s = 60.0;
  double covariance_inflation = 4.0;  // the saved covariance is multiplied by it at load
};

enum class LogLevel { Error = 3, Warning = 4, Notice = 5, Info = 6, Debug = 7 };

struct DaemonConfig {
  ThreadsConfig threads;
  RecordingConfig recording;
  StateFileConfig state;
  LogLevel log_level = LogLevel::Info;
};

}  // namespace navd

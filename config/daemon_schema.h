// The daemon's own sections of the schema (config/daemon_config.h,
// docs/config.md): [threads.*], [recording], [state] and [log]. Part of
// visit_schema (config_schema.h); internal to navconfig.
#pragma once

#include <array>

#include "config/schema_types.h"

namespace navd::config_detail {

constexpr std::array<Choice<LogLevel>, 5> kLogLevel{{{"error", LogLevel::Error},
                                                     {"warning", LogLevel::Warning},
                                                     {"notice", LogLevel::Notice},
                                                     {"info", LogLevel::Info},
                                                     {"debug", LogLevel::Debug}}};

template <class V, class Thread>
void visit_thread(V& v, const char* section, const char* what, Thread& t) {
  v.section(section, what);
  v.integer("priority", t.priority, 0, 99, "SCHED_FIFO priority 1..99; 0: normal scheduling");
  v.int_list("cpus", t.cpus, 0, 1023, "CPUs it may run on; []: any");
}

template <class V, class Config>
void visit_daemon(V& v, Config& c) {
  auto& t = c.daemon.threads;
  v.section("threads", "real-time settings (refused ones are logged once and skipped)");
  v.flag("mlockall", t.mlockall, "lock the process's memory (mlockall MCL_CURRENT | MCL_FUTURE)");
  visit_thread(v, "threads.filter", "the filter thread", t.filter);
  visit_thread(v, "threads.imu", "the IMU's driver thread", t.imu);
  visit_thread(v, "threads.gps", "the GPS's driver thread", t.gps);
  visit_thread(v, "threads.mag", "the magnetometer's driver thread", t.mag);
  visit_thread(v, "threads.recorder", "the recorder thread", t.recorder);

  auto& r = c.daemon.recording;
  v.section("recording", "navlog recording of every raw stream (docs/daemon.md)");
  v.flag("enabled", r.enabled, "record");
  v.text("directory", r.directory, "where the navlog files go");
  v.number("flush_interval_s", r.flush_interval_s, kSI, Range::Positive, "write buffered records this often");
  v.integer("max_file_bytes", r.max_file_bytes, 4096, std::int64_t{1} << 50, "rotate at this size");
  v.number("max_file_s", r.max_file_s, kSI, Range::Positive, "rotate at this age");
  v.integer("min_free_bytes", r.min_free_bytes, 0, std::int64_t{1} << 60,
            "stop recording when the file system has less free");
  v.integer("queue_bytes", r.queue_bytes, 4096, std::int64_t{1} << 30, "record queue per driver thread");

  auto& s = c.daemon.state;
  v.section("state", "the warm-start state file: the estimated sensor errors");
  v.text("file", s.file, "empty: no state file");
  v.number("save_interval_s", s.save_interval_s, kSI, Range::Positive, "also saved at stop");
  v.number("covariance_inflation", s.covariance_inflation, kSI, Range::Positive,
           "the saved covariance is multiplied by this at start (>= 1)");

  v.section("log", "navd's log on stderr (journald)");
  v.choice("level", c.daemon.log_level, kLogLevel, "error, warning, notice, info or debug");
}

}  // namespace navd::config_detail

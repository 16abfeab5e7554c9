// The STATUS datagram (docs/status.md): what the daemon knows about its own
// health, as a plain struct it fills and a JSON encoding. Fixed capacity, so
// that filling and encoding it allocate nothing on the filter thread. Names
// are pointers to strings the daemon owns for its whole run (config names,
// StateLayout::state_name).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "filter/solution.h"
#include "runtime/nav_report.h"

namespace navd::runtime {

constexpr int kMaxStatusSensors = 8;
constexpr int kMaxStatusQueues = 16;
constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();  // null in the JSON

struct SensorStatus {
  const char* name = "";
  double rate_hz = 0.0;    // samples per second over the last reporting interval
  double age_s = kUnknown;  // since the last sample arrived; unknown before the first
  std::int64_t decode_errors = 0;
  bool stale = false;    // the transport's health says stale, or the driver thread is stalled
  std::int64_t reconnects = 0;
  double temperature_C = kUnknown;  // the sensor's own temperature, where it reports one
  bool stalled = false;  // the driver thread has not come back from its device (daemon/sensor_thread.h)
};

struct QueueStatus {
  const char* name = "";
  std::int64_t capacity = 0;
  std::int64_t high_water = 0;  // most elements held at once since start
  std::int64_t drops = 0;       // pushes refused because the queue was full
};

/// One estimated sensor error (solution.csv's names and units).
struct SensorErrorStatus {
  const char* name = "";
  double value = 0.0, sigma = 0.0;
};

struct RecorderStatus {
  const char* state = "off";  // off, recording, stopped_disk_full (the free-space guard), failed
  char file[256] = {};        // the navlog being written or last written; empty when none
  std::int64_t bytes = 0;     // written to every file of the run
  std::int64_t drops = 0;     // records lost: queue full, or arriving while not recording
  std::int64_t rotations = 0;
};

struct DaemonFigures {
  double cpu_percent = kUnknown;  // of one core, the whole process
  double latency_p50_ms = kUnknown, latency_p99_ms = kUnknown;  // newest IMU sample -> UDP send
  double tick_jitter_p50_ms = kUnknown, tick_jitter_p99_ms = kUnknown;  // filter tick lateness
};

struct StatusReport {
  std::int64_t t_ns = 0;  // monotonic time of the report
  GpsTime time;
  NavStatus mode = NavStatus::Aligning;
  double uptime_s = 0.0;
  std::array<SensorStatus, kMaxStatusSensors> sensors{};
  int n_sensors = 0;
  std::array<QueueStatus, kMaxStatusQueues> queues{};
  int n_queues = 0;
  NavCounters filter;
  std::array<SensorErrorStatus, kMaxStates> sensor_errors{};
  int n_sensor_errors = 0;
  RecorderStatus recorder;
  DaemonFigures daemon;
};

/// Sets report.sensor_errors to the estimated sensor errors of `s` (every
/// active sensor state of L, solution.csv's order and names) with their
/// one-sigma.
void set_sensor_errors(const Solution& s, const StateLayout& L, StatusReport& report);

/// Writes the STATUS datagram into buf (8 KiB suffices for full tables);
/// returns its length, or 0 when it does not fit. Does not allocate.
std::size_t encode_status(const StatusReport& r, const char* device, char* buf, std::size_t capacity);

}  // namespace navd::runtime

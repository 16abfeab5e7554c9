// navd live's filter thread: on a timerfd at the IMU's rate it ticks the
// FilterLoop (drain the queues, feed the one feeding loop), publishes NAV
// and NMEA as solutions come out and STATUS at its rate, pings the systemd
// watchdog, and measures itself for STATUS (tick lateness, the latency from
// the newest IMU sample's arrival to the NAV send, the process's CPU use,
// per-sensor rates and ages). After construction none of that allocates or
// blocks (test_daemon: FilterThreadAllocation): the other threads hand it
// new UDP destinations (SIGHUP) and take its sensor-error snapshots through
// single-slot mailboxes it only swaps.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "config/config_loader.h"
#include "daemon/filter_loop.h"
#include "daemon/notify.h"
#include "daemon/sensor_thread.h"
#include "daemon/udp_publisher.h"
#include "daemon/window_stats.h"
#include "filter/sensor_errors.h"
#include "runtime/nmea_output.h"
#include "runtime/status_report.h"

namespace navd::daemon {

class Recorder;

/// A sensor as STATUS shows it: its name, which queue carries its samples,
/// and its driver thread's health (null: no driver thread, e.g. a test).
struct SensorView {
  std::string name;
  drv::Source source = drv::Source::Imu;
  const SensorHealth* health = nullptr;
};

/// Samples of the tick lateness and the latency kept for the quantiles.
constexpr std::size_t kFigureWindow = 2000;

class FilterThread {
 public:
  /// warm: sensor errors to start from (a warm start), or null. recorder may
  /// be null. Throws for a config the Navigator rejects or a UDP setting the
  /// system refuses.
  FilterThread(const NavdConfig& cfg, const MagneticReference* ref, SensorQueues& q, std::vector<SensorView> sensors,
               const Recorder* recorder, const SensorErrors* warm);
  ~FilterThread();
  FilterThread(const FilterThread&) = delete;
  FilterThread& operator=(const FilterThread&) = delete;

  /// Starts the thread and applies its real-time settings (refusals logged).
  void start(const ThreadSettings& settings);
  /// Joins the thread, then sends a last STATUS and STOPPING=1.
  void stop();
  const Notifier& notifier() const { return notify_; }

  /// One pass of the thread's loop for a timer expiry due at due_ns
  /// (monotonic): take offered streams, tick, publish, status, watchdog,
  /// snapshot. The thread calls it; a test may call it from its own thread
  /// instead of start().
  void step(std::int64_t due_ns);

  /// From another thread (SIGHUP): new destinations and rates for the filter
  /// thread to install before its next tick; `t` then holds what an earlier
  /// offer replaced, to free on the caller's thread. False, and nothing
  /// offered, while an earlier offer is not yet taken.
  bool offer_streams(UdpPublisher::StreamTargets& t);
  /// From another thread: the newest sensor-error snapshot (taken every
  /// save_interval_s once aligned); false when none is new since the last call.
  bool take_sensor_errors(SensorErrors& out);
  /// After stop(), or before start(): the Navigator's sensor errors now.
  SensorErrors sensor_errors() const { return loop_.feed().navigator().sensor_errors(); }
  const FilterLoop& loop() const { return loop_; }
  const UdpPublisher& publisher() const { return pub_; }

 private:
  runtime::FeedSinks sinks();
  void publish(const Solution& s);
  void publish_status(std::int64_t now);
  void fill_sensors(std::int64_t now);
  void run();

  const NavdConfig& cfg_;
  const StateLayout layout_;
  std::vector<SensorView> sensors_;
  const Recorder* recorder_;
  Notifier notify_;
  UdpPublisher pub_;
  runtime::NmeaOutputConfig nmea_cfg_;
  FilterLoop loop_;
  SensorQueues& q_;
  std::array<char, 8192> buf_{};
  runtime::StatusReport report_;
  Solution last_;
  bool have_solution_ = false;
  const long period_ns_;
  const std::int64_t watchdog_ns_;  // half of systemd's WatchdogSec; 0: no watchdog
  const std::int64_t snapshot_ns_;
  std::int64_t next_watchdog_ns_ = 0, next_snapshot_ns_ = 0, started_ns_ = 0;

  // STATUS figures.
  WindowStats lateness_ms_{kFigureWindow}, latency_ms_{kFigureWindow};
  std::int64_t last_status_ns_ = 0, last_cpu_ns_ = 0;
  std::uint64_t counted_[3] = {};

  // Mailboxes (see offer_streams, take_sensor_errors).
  enum : int { kEmpty, kOffered, kTaken };
  std::atomic<int> streams_state_{kEmpty};
  UdpPublisher::StreamTargets offered_;
  std::atomic<bool> snapshot_ready_{false};
  SensorErrors snapshot_;

  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace navd::daemon

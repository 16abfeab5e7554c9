#include "daemon/live.h"

#include <signal.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <stdexcept>
#include <thread>
#include <vector>

#include "config/thermal_rule.h"
#include "daemon/filter_loop.h"
#include "daemon/log.h"
#include "daemon/notify.h"
#include "daemon/sensor_thread.h"
#include "daemon/udp_publisher.h"
#include "drivers/imu/calibration_file.h"
#include "drivers/transport/clock.h"
#include "runtime/log_inputs.h"
#include "runtime/magnetic_setup.h"
#include "runtime/nmea_output.h"
#include "runtime/sensor_set.h"
#include "runtime/status_report.h"

namespace navd::daemon {
namespace {

// Decoded samples into the sensor queues, from the driver threads; each
// queue has exactly one producing thread, as SampleQueue requires.
class QueueSink final : public drv::SampleSink {
 public:
  explicit QueueSink(SensorQueues& q) : q_(q) {}
  void imu(const drv::ImuReading& r) override { q_.imu.push(r); }
  void gps(const drv::GpsReading& r) override { q_.gps.push(r); }
  void mag(const drv::MagReading& r) override { q_.mag.push(r); }

 private:
  SensorQueues& q_;
};

drv::ImuCalibration live_calibration(const NavdConfig& cfg) {
  if (cfg.devices.imu_calibration_file.empty()) {
    log(Priority::Warning, "no [imu.device] calibration_file: the card's volts go through the default calibration");
    return {};
  }
  return runtime::choose_calibration(cfg, "", "").calibration;
}

sigset_t stop_signals() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGTERM);
  sigaddset(&s, SIGINT);
  return s;
}

template <class Q>
runtime::QueueStatus queue_status(const char* name, const Q& q) {
  return {name, static_cast<std::int64_t>(q.capacity()), static_cast<std::int64_t>(q.high_water()),
          static_cast<std::int64_t>(q.drops())};
}

// The filter thread's state: everything it touches is set up before it runs.
class FilterThread {
 public:
  FilterThread(const NavdConfig& cfg, const MagneticReference* ref, SensorQueues& q,
               const std::vector<std::unique_ptr<SensorThread>>& sensors)
      : cfg_(cfg),
        layout_(cfg.filter.states),
        q_(q),
        sensors_(sensors),
        pub_(cfg.output.udp),
        loop_(cfg, ref, decoder_removes_thermal_bias(cfg.filter), sinks(), q),
        period_ns_(s_to_ns(1.0 / cfg.filter.imu.rate_hz)),
        watchdog_ns_(notify_.watchdog_timeout_ns() / 2) {
    runtime::set_talker(nmea_cfg_, cfg.output.udp.nmea_talker.c_str());
    for (const auto& t : sensors_) names_.push_back(t->device().name());
  }

  void start() { thread_ = std::thread([this] { run(); }); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    publish_status(drv::monotonic_ns());
    notify_.stopping();
  }
  const Notifier& notifier() const { return notify_; }

 private:
  runtime::FeedSinks sinks() {
    runtime::FeedSinks s;
    s.solution = [this](const Solution& sol) { publish(sol); };
    return s;
  }

  void publish(const Solution& s) {
    last_ = s;
    have_solution_ = true;
    const runtime::GpsTime t;  // GPS time of the solution: not yet carried from the decoder
    if (pub_.due(UdpStream::Nav, s.t_ns))
      if (const std::size_t n = runtime::encode_nav(s, t, cfg_.output.udp.device.c_str(), buf_.data(), buf_.size()))
        pub_.send(UdpStream::Nav, buf_.data(), n);
    if (pub_.due(UdpStream::Nmea, s.t_ns))
      if (const std::size_t n = runtime::encode_nmea_sentences(s, t, nmea_cfg_, buf_.data(), buf_.size()))
        pub_.send(UdpStream::Nmea, buf_.data(), n);
  }

  void publish_status(std::int64_t now) {
    runtime::StatusReport& r = report_;
    r.t_ns = now;
    r.mode = loop_.feed().navigator().status();
    r.filter = loop_.feed().navigator().counters();
    r.n_sensors = 0;
    for (const auto& st : sensors_) {
      if (r.n_sensors == runtime::kMaxStatusSensors) break;
      runtime::SensorStatus& s = r.sensors[r.n_sensors++];
      s.name = names_[r.n_sensors - 1].c_str();
      s.stale = st->health().stale;
      s.reconnects = static_cast<std::int64_t>(st->health().reconnects);
      s.decode_errors = static_cast<std::int64_t>(st->health().decode_errors);
    }
    r.n_queues = 3;
    r.queues[0] = queue_status("imu", q_.imu);
    r.queues[1] = queue_status("gps", q_.gps);
    r.queues[2] = queue_status("mag", q_.mag);
    if (have_solution_) runtime::set_sensor_errors(last_, layout_, r);
    if (const std::size_t n = runtime::encode_status(r, cfg_.output.udp.device.c_str(), buf_.data(), buf_.size()))
      pub_.send(UdpStream::Status, buf_.data(), n);
  }

  void run() {
    const int tfd = timerfd_create(CLOCK_MONOTONIC, TFD_CLOEXEC);
    const itimerspec spec{{0, period_ns_}, {0, period_ns_}};
    timerfd_settime(tfd, 0, &spec, nullptr);
    std::int64_t next_watchdog = 0;
    while (!stop_) {
      std::uint64_t expirations = 0;
      if (read(tfd, &expirations, sizeof expirations) != sizeof expirations) continue;
      loop_.tick();
      const std::int64_t now = drv::monotonic_ns();
      if (pub_.due(UdpStream::Status, now)) publish_status(now);
      if (watchdog_ns_ > 0 && now >= next_watchdog) {
        notify_.watchdog();
        next_watchdog = now + watchdog_ns_;
      }
    }
    close(tfd);
  }

  const NavdConfig& cfg_;
  const StateLayout layout_;
  SensorQueues& q_;
  const std::vector<std::unique_ptr<SensorThread>>& sensors_;
  Notifier notify_;
  UdpPublisher pub_;
  runtime::NmeaOutputConfig nmea_cfg_;
  FilterLoop loop_;
  std::array<char, 8192> buf_{};
  runtime::StatusReport report_;
  std::vector<std::string> names_;
  Solution last_;
  bool have_solution_ = false;
  const long period_ns_;
  const std::int64_t watchdog_ns_;  // half of systemd's WatchdogSec; 0: no watchdog
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

int run_live(const NavdConfig& cfg_in, const std::string& config_path) {
  // Every thread inherits the mask: the stop signals reach only sigwait below.
  const sigset_t stop = stop_signals();
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);

  const drv::ImuCalibration cal = live_calibration(cfg_in);
  const NavdConfig cfg = runtime::config_for_decoded(cfg_in, cal);
  std::unique_ptr<MagneticReference> ref;
  if (cfg.filter.mag.mode != MagMode::Off)
    ref = std::make_unique<MagneticReference>(runtime::magnetic_reference(cfg.filter));
  runtime::SensorSet sensors(cfg.devices, cal);
  SensorQueues queues(QueueSizes{});
  QueueSink sink(queues);

  std::vector<std::unique_ptr<SensorThread>> threads;
  std::unique_ptr<Device> devices[] = {make_imu_device(cfg, sensors.imu(), sink), make_gps_device(cfg, sink),
                                       make_mag_device(cfg, sensors.mag(), sink)};
  for (auto& d : devices)
    if (d) threads.push_back(std::make_unique<SensorThread>(std::move(d)));
  if (threads.empty()) throw std::runtime_error(config_path + ": no device has a link ([*.device] link)");

  FilterThread filter(cfg, ref.get(), queues, threads);
  for (auto& t : threads) t->start();
  filter.start();
  filter.notifier().ready();
  log(Priority::Info, "running with " + std::to_string(threads.size()) + " sensors; config " + config_path);

  int sig = 0;
  sigwait(&stop, &sig);
  log(Priority::Info, std::string("stopping on ") + (sig == SIGINT ? "SIGINT" : "SIGTERM"));
  for (auto& t : threads) t->stop();
  filter.stop();
  return 0;
}

}  // namespace navd::daemon

#include "daemon/filter_thread.h"

#include <sys/timerfd.h>
#include <time.h>
#include <unistd.h>

#include "config/thermal_rule.h"
#include "daemon/realtime.h"
#include "daemon/recorder.h"
#include "drivers/transport/clock.h"

namespace navd::daemon {
namespace {

template <class Q>
runtime::QueueStatus queue_status(const char* name, const Q& q) {
  return {name, static_cast<std::int64_t>(q.capacity()), static_cast<std::int64_t>(q.high_water()),
          static_cast<std::int64_t>(q.drops())};
}

std::int64_t process_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

constexpr double kNsPerMs = 1e6;

}  // namespace

FilterThread::FilterThread(const NavdConfig& cfg, const MagneticReference* ref, SensorQueues& q,
                           std::vector<SensorView> sensors, const Recorder* recorder, const SensorErrors* warm)
    : cfg_(cfg),
      layout_(cfg.filter.states),
      sensors_(std::move(sensors)),
      recorder_(recorder),
      pub_(cfg.output.udp),
      loop_(cfg, ref, decoder_removes_thermal_bias(cfg.filter), sinks(), q),
      q_(q),
      period_ns_(s_to_ns(1.0 / cfg.filter.imu.rate_hz)),
      watchdog_ns_(notify_.watchdog_timeout_ns() / 2),
      snapshot_ns_(s_to_ns(cfg.daemon.state.save_interval_s)) {
  runtime::set_talker(nmea_cfg_, cfg.output.udp.nmea_talker.c_str());
  if (warm) loop_.warm_start(*warm);
  started_ns_ = last_status_ns_ = drv::monotonic_ns();
  last_cpu_ns_ = process_cpu_ns();
  next_snapshot_ns_ = started_ns_ + snapshot_ns_;
}

FilterThread::~FilterThread() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void FilterThread::start(const ThreadSettings& settings) {
  thread_ = std::thread([this] { run(); });
  apply_thread_settings(thread_.native_handle(), "navd-filter", settings);
}

void FilterThread::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  publish_status(drv::monotonic_ns());
  notify_.stopping();
}

runtime::FeedSinks FilterThread::sinks() {
  runtime::FeedSinks s;
  s.solution = [this](const Solution& sol) { publish(sol); };
  return s;
}

void FilterThread::publish(const Solution& s) {
  last_ = s;
  have_solution_ = true;
  const runtime::GpsTime t = loop_.gps_time_at(s.t_ns);
  if (pub_.due(UdpStream::Nav, s.t_ns))
    if (const std::size_t n = runtime::encode_nav(s, t, cfg_.output.udp.device.c_str(), buf_.data(), buf_.size())) {
      if (pub_.send(UdpStream::Nav, buf_.data(), n) > 0) {
        const std::int64_t arrived = loop_.feeding_arrival_ns();
        if (arrived > 0) latency_ms_.add(static_cast<double>(drv::monotonic_ns() - arrived) / kNsPerMs);
      }
    }
  if (pub_.due(UdpStream::Nmea, s.t_ns))
    if (const std::size_t n = runtime::encode_nmea_sentences(s, t, nmea_cfg_, buf_.data(), buf_.size()))
      pub_.send(UdpStream::Nmea, buf_.data(), n);
}

void FilterThread::fill_sensors(std::int64_t now) {
  runtime::StatusReport& r = report_;
  const double interval_s = ns_to_s(now - last_status_ns_);
  r.n_sensors = 0;
  for (const SensorView& v : sensors_) {
    if (r.n_sensors == runtime::kMaxStatusSensors) break;
    runtime::SensorStatus& s = r.sensors[r.n_sensors++];
    const int k = static_cast<int>(v.source);
    const ArrivalStats& a = loop_.arrivals(v.source);
    s.name = v.name.c_str();
    s.rate_hz = interval_s > 0.0 ? static_cast<double>(a.count - counted_[k]) / interval_s : 0.0;
    s.age_s = a.last_arrival_ns == INT64_MIN ? runtime::kUnknown : ns_to_s(now - a.last_arrival_ns);
    s.temperature_C = a.has_temperature ? a.temp_C : runtime::kUnknown;
    if (v.health) {
      // A stalled thread cannot mark its own stream stale.
      s.stalled = stalled(*v.health, now);
      s.stale = v.health->stale || s.stalled;
      s.reconnects = static_cast<std::int64_t>(v.health->reconnects);
      s.decode_errors = static_cast<std::int64_t>(v.health->decode_errors);
    }
  }
  for (int k = 0; k < 3; ++k) counted_[k] = loop_.arrivals(static_cast<drv::Source>(k)).count;
}

void FilterThread::publish_status(std::int64_t now) {
  runtime::StatusReport& r = report_;
  const Navigator& nav = loop_.feed().navigator();
  r.t_ns = now;
  r.uptime_s = ns_to_s(now - started_ns_);
  r.time = loop_.gps_time_at(now);
  r.mode = nav.status();
  r.filter = nav.counters();
  fill_sensors(now);
  r.n_queues = 3;
  r.queues[0] = queue_status("imu", q_.imu);
  r.queues[1] = queue_status("gps", q_.gps);
  r.queues[2] = queue_status("mag", q_.mag);
  if (have_solution_) runtime::set_sensor_errors(last_, layout_, r);
  if (recorder_) recorder_->fill(r.recorder);
  const std::int64_t cpu = process_cpu_ns();
  if (now > last_status_ns_)
    r.daemon.cpu_percent = 100.0 * static_cast<double>(cpu - last_cpu_ns_) / static_cast<double>(now - last_status_ns_);
  last_cpu_ns_ = cpu;
  last_status_ns_ = now;
  r.daemon.latency_p50_ms = latency_ms_.quantile(0.5);
  r.daemon.latency_p99_ms = latency_ms_.quantile(0.99);
  r.daemon.tick_jitter_p50_ms = lateness_ms_.quantile(0.5);
  r.daemon.tick_jitter_p99_ms = lateness_ms_.quantile(0.99);
  if (const std::size_t n = runtime::encode_status(r, cfg_.output.udp.device.c_str(), buf_.data(), buf_.size()))
    pub_.send(UdpStream::Status, buf_.data(), n);
}

bool FilterThread::offer_streams(UdpPublisher::StreamTargets& t) {
  if (streams_state_.load(std::memory_order_acquire) == kOffered) return false;
  std::swap(offered_, t);
  streams_state_.store(kOffered, std::memory_order_release);
  return true;
}

bool FilterThread::take_sensor_errors(SensorErrors& out) {
  if (!snapshot_ready_.load(std::memory_order_acquire)) return false;
  out = snapshot_;
  snapshot_ready_.store(false, std::memory_order_release);
  return true;
}

void FilterThread::step(std::int64_t due_ns) {
  if (streams_state_.load(std::memory_order_acquire) == kOffered) {
    pub_.take_streams(offered_);
    streams_state_.store(kTaken, std::memory_order_release);
  }
  // The wake's lateness against the grid, before the tick's own work.
  lateness_ms_.add(static_cast<double>(drv::monotonic_ns() - due_ns) / kNsPerMs);
  loop_.tick();
  const std::int64_t now = drv::monotonic_ns();
  if (pub_.due(UdpStream::Status, now)) publish_status(now);
  if (now >= next_snapshot_ns_ && !snapshot_ready_.load(std::memory_order_acquire)) {
    snapshot_ = loop_.feed().navigator().sensor_errors();
    if (snapshot_.n > 0) snapshot_ready_.store(true, std::memory_order_release);
    next_snapshot_ns_ = now + snapshot_ns_;
  }
  if (watchdog_ns_ > 0 && now >= next_watchdog_ns_) {
    notify_.watchdog();
    next_watchdog_ns_ = now + watchdog_ns_;
  }
}

void FilterThread::run() {
  const int tfd = timerfd_create(CLOCK_MONOTONIC, TFD_CLOEXEC);
  // Absolute expirations t0 + k period: the k-th is due then, whenever the
  // thread wakes, so the lateness is measured against the grid.
  const std::int64_t t0 = drv::monotonic_ns();
  const itimerspec spec{{0, period_ns_},
                        {static_cast<time_t>((t0 + period_ns_) / 1'000'000'000),
                         static_cast<long>((t0 + period_ns_) % 1'000'000'000)}};
  timerfd_settime(tfd, TFD_TIMER_ABSTIME, &spec, nullptr);
  std::uint64_t ticks = 0;
  while (!stop_) {
    std::uint64_t expirations = 0;
    if (read(tfd, &expirations, sizeof expirations) != sizeof expirations) continue;
    ticks += expirations;
    step(t0 + static_cast<std::int64_t>(ticks) * period_ns_);
  }
  close(tfd);
}

}  // namespace navd::daemon

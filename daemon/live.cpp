#include "daemon/live.h"

#include <signal.h>
#include <time.h>

#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "daemon/filter_thread.h"
#include "daemon/log.h"
#include "daemon/realtime.h"
#include "daemon/record_queue.h"
#include "daemon/recorder.h"
#include "daemon/sensor_thread.h"
#include "drivers/imu/calibration_file.h"
#include "drivers/transport/clock.h"
#include "drivers/navlog/navlog_writer.h"
#include "runtime/calibration_prior.h"
#include "runtime/log_inputs.h"
#include "runtime/magnetic_setup.h"
#include "runtime/sensor_set.h"
#include "runtime/state_file.h"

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
  drv::ImuCalibration cal = runtime::choose_calibration(cfg, "", "").calibration;
  const std::string prior = runtime::describe(runtime::uncertainty_at_rest(cfg, cal));
  if (!prior.empty()) log(Priority::Info, prior);
  return cal;
}

sigset_t handled_signals() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGTERM);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGHUP);
  return s;
}

// The navlog header of the recordings: the config and calibration in force.
drv::navlog::Header recording_header(const NavdConfig& cfg, const drv::ImuCalibration& cal) {
  std::ostringstream c;
  drv::write_calibration(cal, c);
  return drv::navlog::make_header("navd " NAVD_VERSION, to_toml(cfg), c.str());
}

// Warm start: the state file's sensor errors, or null (reported why).
std::unique_ptr<SensorErrors> load_warm_start(const NavdConfig& cfg) {
  const StateFileConfig& s = cfg.daemon.state;
  if (s.file.empty()) return nullptr;
  runtime::StateFileLoad r = runtime::load_state_file(s.file, StateLayout(cfg.filter.states), s.covariance_inflation);
  if (!r.errors) {
    log(r.problem == "missing" ? Priority::Notice : Priority::Warning,
        "state file " + s.file + ": " + r.problem + "; ignored, a cold start");
    return nullptr;
  }
  log(Priority::Info, "state file " + s.file + ": warm start from " + std::to_string(r.errors->n) +
                          " sensor-error states, covariance x " + std::to_string(s.covariance_inflation));
  return std::make_unique<SensorErrors>(*r.errors);
}

void save_state(const NavdConfig& cfg, const SensorErrors& e) {
  if (cfg.daemon.state.file.empty() || e.n == 0) return;
  try {
    runtime::save_state_file(cfg.daemon.state.file, e, StateLayout(cfg.filter.states));
  } catch (const std::exception& ex) {
    log(Priority::Warning, ex.what());
  }
}

// SIGHUP: what can change live (docs/config.md) from the file again; a bad
// file is logged with its file:line: key and changes nothing.
void reload(const std::string& path, FilterThread& filter) {
  try {
    const NavdConfig c = load_config(path);
    UdpPublisher::StreamTargets t = UdpPublisher::resolve(c.output.udp);
    if (!filter.offer_streams(t)) {
      log(Priority::Warning, "SIGHUP: the previous reload is not yet in force; try again");
      return;
    }
    set_log_level(c.daemon.log_level);
    log(Priority::Info, "SIGHUP: reloaded the outputs and the log level from " + path);
  } catch (const std::exception& e) {
    log(Priority::Error, std::string("SIGHUP: ") + e.what() + "; the old settings stay");
  }
}

struct Sensor {
  std::unique_ptr<Device> device;
  const char* thread_name;
  const ThreadSettings* settings;
  drv::Source source;
};

}  // namespace

int run_live(const NavdConfig& cfg_in, const std::string& config_path) {
  // Every thread inherits the mask: the signals reach only sigtimedwait below.
  const sigset_t signals = handled_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  set_log_level(cfg_in.daemon.log_level);
  lock_memory(cfg_in.daemon.threads.mlockall);

  const drv::ImuCalibration cal = live_calibration(cfg_in);
  const NavdConfig cfg = runtime::config_for_decoded(cfg_in, cal);
  std::unique_ptr<MagneticReference> ref;
  if (cfg.filter.mag.mode != MagMode::Off)
    ref = std::make_unique<MagneticReference>(runtime::magnetic_reference(cfg.filter));
  runtime::SensorSet decoders(cfg.devices, cal);
  SensorQueues queues(QueueSizes{});
  QueueSink sink(queues);

  const RecordingConfig& rec = cfg.daemon.recording;
  const std::size_t rq = static_cast<std::size_t>(rec.queue_bytes);
  RecordQueue record_queues[] = {RecordQueue(rec.enabled ? rq : 1), RecordQueue(rec.enabled ? rq : 1),
                                 RecordQueue(rec.enabled ? rq : 1)};
  const auto recorder_of = [&](int i) -> drv::RecordSink* { return rec.enabled ? &record_queues[i] : nullptr; };
  const ThreadsConfig& th = cfg.daemon.threads;
  Sensor sensors[] = {
      {make_imu_device(cfg, decoders.imu(), sink, recorder_of(0)), "navd-imu", &th.imu, drv::Source::Imu},
      {make_gps_device(cfg, sink, recorder_of(1)), "navd-gps", &th.gps, drv::Source::Gps},
      {make_mag_device(cfg, decoders.mag(), sink, recorder_of(2)), "navd-mag", &th.mag, drv::Source::Mag}};
  std::vector<std::unique_ptr<SensorThread>> threads;
  std::vector<SensorView> views;
  for (Sensor& s : sensors) {
    if (!s.device) continue;
    const std::string name = s.device->name();
    threads.push_back(std::make_unique<SensorThread>(std::move(s.device), s.thread_name, *s.settings));
    views.push_back({name, s.source, &threads.back()->health()});
  }
  if (threads.empty()) throw std::runtime_error(config_path + ": no device has a link ([*.device] link)");

  Recorder recorder(rec, recording_header(cfg_in, cal), {&record_queues[0], &record_queues[1], &record_queues[2]});
  const std::unique_ptr<SensorErrors> warm = load_warm_start(cfg);
  FilterThread filter(cfg, ref.get(), queues, std::move(views), rec.enabled ? &recorder : nullptr, warm.get());
  recorder.start(th.recorder);
  for (auto& t : threads) t->start();
  filter.start(th.filter);
  filter.notifier().ready();
  log(Priority::Info, "running with " + std::to_string(threads.size()) + " sensors; config " + config_path);

  // The main thread: signals, and between them the state file's saving and
  // the news of a driver thread that stalls or runs again.
  const timespec wake{1, 0};
  std::vector<bool> told_stalled(threads.size(), false);
  int sig = 0;
  for (;;) {
    sig = sigtimedwait(&signals, nullptr, &wake);
    if (sig == SIGTERM || sig == SIGINT) break;
    if (sig == SIGHUP) reload(config_path, filter);
    SensorErrors e;
    if (filter.take_sensor_errors(e)) save_state(cfg, e);
    const std::int64_t now_ns = drv::monotonic_ns();
    for (std::size_t i = 0; i < threads.size(); ++i)
      if (const bool s = stalled(threads[i]->health(), now_ns); s != told_stalled[i]) {
        told_stalled[i] = s;
        log(s ? Priority::Error : Priority::Notice,
            threads[i]->device().name() + (s ? ": the driver thread has not come back from the device for over " +
                                std::to_string(kDriverStall_ns / 1'000'000'000) +
                                " s (stalled); its stream is stale, the other sensors go on"
                          : ": the driver thread runs again"));
      }
  }
  log(Priority::Info, std::string("stopping on ") + (sig == SIGINT ? "SIGINT" : "SIGTERM"));
  for (auto& t : threads) t->stop();
  filter.stop();
  recorder.stop();
  save_state(cfg, filter.sensor_errors());
  return 0;
}

}  // namespace navd::daemon

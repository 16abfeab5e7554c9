// navd live on a simulated drive, end to end, as on the vehicle but with
// `navtool replay` as the devices: the recording's GPS bytes on a pty, the
// ADC card and the fluxgate's ADC module served over Modbus TCP on
// 127.0.0.1; navd (its own process, the test's NOTIFY_SOCKET, a systemd
// watchdog interval) started on a config rewritten to name those endpoints
// and loopback UDP ports of the test's, where a listener keeps every NAV,
// STATUS and NMEA datagram with its arrival time.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "config/config_loader.h"
#include "tests/replay/replay_process.h"
#include "tests/support/navd_process.h"
#include "tests/support/notify_socket.h"
#include "tests/support/temp_dir.h"
#include "tools/mon/udp_listener.h"
#include "tools/post/eval.h"

namespace navd::test {

/// The slack an end-to-end run gets beyond the offline accuracy targets, for
/// real time only: position (m), velocity (m/s), attitude (deg). navd live
/// stamps samples with their arrival times (the IMU's clock model, the GPS
/// clock's minimum filter: docs/drivers_imu.md, docs/gps.md) where the
/// offline run has the recording's; the stamps stay within about 0.2 ms of
/// the recorded times (the poll's phase sweep, 0.22 ms a read, and the
/// model's 200 ppm leak), which at 15 m/s, 2 m/s^2 and 15 deg/s is 3 mm,
/// 0.4 mm/s (1 mm/s with the output's 1 mm/s rounding) and 0.003 deg.
constexpr std::array<double, 3> kRealTimeSlack = {0.003, 0.001, 0.003};

/// navd's card poll rate in these runs (LiveDrive's constructor says why).
constexpr double kHilCardPollRateHz = 203.0;

struct Datagram {
  std::int64_t t_rx_ns = 0;  // CLOCK_MONOTONIC when the listener took it
  std::string bytes;
};

/// Two loopback UDP sockets on free ports, read by a thread of their own.
class UdpCapture {
 public:
  UdpCapture();
  ~UdpCapture();
  UdpCapture(const UdpCapture&) = delete;
  UdpCapture& operator=(const UdpCapture&) = delete;
  int json_port() const { return listener_.port(0); }
  int nmea_port() const { return listener_.port(1); }
  /// The JSON datagrams (NAV and STATUS) and the NMEA ones so far.
  std::vector<Datagram> json() const;
  std::vector<Datagram> nmea() const;

 private:
  mon::UdpListener listener_;
  mutable std::mutex m_;
  std::vector<Datagram> json_, nmea_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// A JSON datagram parsed, with its arrival time.
struct Received {
  std::int64_t t_rx_ns = 0;
  nlohmann::json j;
};

/// The datagrams of `cls` ("NAV", "STATUS") among `d`, in arrival order.
std::vector<Received> of_class(const std::vector<Datagram>& d, const std::string& cls);

struct LiveOptions {
  double delay_s = 2.0;  // from the replay's endpoints to its first record: navd's start
  /// Where navd opens the GPS: empty for the replay's pty itself; else a path
  /// the test serves (a relay of the replay's pty, replay_gps_link()).
  std::string gps_path;
  std::function<void(NavdConfig&)> edit_config;               // after the endpoints are set
  std::vector<std::pair<std::string, std::string>> navd_env;  // e.g. LD_PRELOAD
  double watchdog_s = 2.0;  // WATCHDOG_USEC given to navd: it pings every half of it
};

class LiveDrive {
 public:
  /// `drive_dir`: a `navtool sim` output (navd.toml, raw.navlog, truth.csv)
  /// whose fluxgate is a Modbus module (`[raw] mag_frames = "modbus"`). Starts
  /// the replay, writes navd's config into `dir`, starts the listener and navd.
  LiveDrive(const TempDir& dir, const std::string& drive_dir, LiveOptions o = {});

  ReplayProcess& replay() { return *replay_; }
  NavdProcess& navd() { return *navd_; }
  NotifySocket& notify() { return notify_; }
  const UdpCapture& udp() const { return udp_; }
  const NavdConfig& config() const { return cfg_; }
  const std::string& config_path() const { return config_path_; }
  /// The replay's GPS pty (its symlink), for a relay to read.
  std::string replay_gps_link() const { return dir_.file("replay-gps"); }
  /// navd's monotonic time minus the recording's (the replay's "clock:" line):
  /// NAV's t_mono_s minus this is the truth's t_s.
  double clock_offset_s() const { return clock_offset_s_; }
  /// navd's monotonic instant of recording time t_s.
  std::int64_t mono_ns(double t_s) const;

  /// Waits for the replay to end by itself (at most timeout_s); its exit
  /// status, and its report into `report`.
  int wait_replay(double timeout_s, std::string* report);

 private:
  const TempDir& dir_;
  std::string drive_dir_;
  std::unique_ptr<ReplayProcess> replay_;
  NotifySocket notify_;
  UdpCapture udp_;
  NavdConfig cfg_;
  std::string config_path_;
  double clock_offset_s_ = 0.0;
  std::unique_ptr<NavdProcess> navd_;
};

/// The NAV datagrams from `from_s` to `until_s` (recording time) evaluated
/// against the drive's truth.csv (tools/post/eval.h, the code of navtool eval).
post::EvalResult evaluate_nav(const std::vector<Datagram>& json, const std::string& drive_dir,
                              double clock_offset_s, double from_s, double until_s = 1e300);

/// The same window of `navtool run --log` on the drive's recording (the
/// offline run of the same bytes, the same filter), against the truth.
post::EvalResult offline_eval(const std::string& drive_dir, double from_s, double until_s = 1e300);

/// The newest STATUS datagram that arrived by `t_rx_ns` (null when none did).
nlohmann::json status_at(const std::vector<Received>& status, std::int64_t t_rx_ns);

/// The WATCHDOG=1 messages among a NotifySocket's.
std::size_t pings(const std::string& notifications);

/// A sensor's entry of a STATUS datagram by its name's start ("imu", "gps", "mag").
nlohmann::json sensor(const nlohmann::json& status, const std::string& name);
/// A queue's entry of a STATUS datagram by name.
nlohmann::json queue(const nlohmann::json& status, const std::string& name);

}  // namespace navd::test

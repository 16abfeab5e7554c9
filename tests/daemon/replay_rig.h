// navd live as a process against real devices, for the tests of
// test_daemon: the van drive played by `navtool replay` over ptys (GPS,
// fluxgate) and a Modbus TCP server on 127.0.0.1 (the ADC card), and a navd
// config (ReplayRig::cfg) that reaches them and sends NAV and STATUS to
// loopback receivers of the test's.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <stdexcept>
#include <string>
#include <thread>

#include "config/config_loader.h"
#include "tests/publish/udp_socket.h"
#include "tests/support/file_bytes.h"
#include "tests/support/temp_dir.h"
#include "tests/support/van_drive.h"

namespace navd::test {

inline pid_t spawn(const std::string& command) {
  const pid_t pid = fork();
  if (pid == 0) {
    setpgid(0, 0);
    execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// Stops a process (SIGTERM) and returns its exit status, -1 when it did not exit.
inline int stop(pid_t pid, double* seconds = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline bool running(pid_t pid) {
  int status = 0;
  return waitpid(pid, &status, WNOHANG) == 0;
}

// `navtool replay` of the van drive onto ptys and a Modbus TCP server, and
// a navd config that reaches them.
class ReplayRig {
 public:
  using json = nlohmann::json;
  using Clock = std::chrono::steady_clock;

  ReplayRig() {
    const std::string out = dir.file("replay.out");
    replay_ = spawn(std::string(NAVD_BINARY_DIR) + "/tools/navtool replay " + van_drive_dir() + "/raw.navlog" +
                    " --gps-pty " + dir.file("gps") + " --mag-pty " + dir.file("mag") + " --imu-tcp 0 --delay 1 > " +
                    out + " 2>&1");
    const std::regex tcp("modbus tcp 127[.]0[.]0[.]1:([0-9]+)");
    for (const auto end = Clock::now() + std::chrono::seconds(20); Clock::now() < end && port_ == 0;) {
      std::smatch m;
      const std::string text = read_file(out);
      if (std::regex_search(text, m, tcp) && std::filesystem::exists(dir.file("mag"))) port_ = std::stoi(m[1]);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (port_ == 0) throw std::runtime_error("navtool replay did not start: " + read_file(out));
    cfg = load_config(van_drive_dir() + "/navd.toml");
    cfg.devices.imu_link.host = "127.0.0.1";
    cfg.devices.imu_link.port = port_;
    cfg.devices.gps_link.path = dir.file("gps");
    cfg.devices.mag_link.path = dir.file("mag");
    cfg.devices.imu_data_ready.enabled = false;
    cfg.devices.gps_pps.enabled = false;
    cfg.devices.imu_calibration_file = van_drive_dir() + "/calibration.toml";
    cfg.output.udp.nav = {{nav.address()}, 10.0};
    cfg.output.udp.status = {{status.address()}, 2.0};
    cfg.output.udp.nmea.destinations.clear();
    cfg.daemon.state.file = dir.file("state");
    cfg.daemon.recording.directory = dir.path();
  }
  ~ReplayRig() {
    if (navd_ > 0 && running(navd_)) stop(navd_);
    stop(replay_);
  }

  /// Writes cfg and starts navd on it; `env`: "NAME=value ..." for navd's
  /// environment (NOTIFY_SOCKET, WATCHDOG_USEC).
  void start_navd(const std::string& env = "") {
    drain_nav();
    write_config();
    navd_ = spawn((env.empty() ? "" : "env " + env + " ") + NAVD_BINARY_DIR + "/daemon/navd --config " + config() +
                  " 2>>" + log());
  }
  void write_config() const { std::ofstream(config()) << to_toml(cfg); }
  /// The next NAV datagram with a solution (not aligning), within `seconds`.
  json wait_for_navigation(double seconds) {
    for (const auto end = Clock::now() + std::chrono::duration<double>(seconds); Clock::now() < end;) {
      const std::string d = nav.receive(200);
      if (!d.empty() && json::parse(d)["navd_mode"] != "aligning") return json::parse(d);
    }
    return {};
  }
  /// NAV datagrams received in `seconds`.
  int count_nav(double seconds) {
    int n = 0;
    for (const auto end = Clock::now() + std::chrono::duration<double>(seconds); Clock::now() < end;)
      if (!nav.receive(50).empty()) ++n;
    return n;
  }
  /// The next STATUS sent from now on.
  json next_status() {
    while (!status.receive(0).empty()) {
    }
    const std::string d = status.receive(2000);
    return d.empty() ? json() : json::parse(d);
  }
  /// Whether navd's journal holds `text` within `seconds` (the main thread
  /// tells its news on a 1 s wake, after STATUS may already show it).
  bool wait_for_log(const std::string& text, double seconds) const {
    for (const auto end = Clock::now() + std::chrono::duration<double>(seconds);;) {
      if (read_file(log()).find(text) != std::string::npos) return true;
      if (Clock::now() >= end) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  void drain_nav() {
    while (!nav.receive(0).empty()) {
    }
  }

  std::string config() const { return dir.file("navd.toml"); }
  std::string log() const { return dir.file("navd.log"); }
  pid_t navd() const { return navd_; }

  TempDir dir;
  LoopbackReceiver nav, status;
  NavdConfig cfg;

 private:
  pid_t replay_ = -1, navd_ = -1;
  int port_ = 0;
};

}  // namespace navd::test

// `navtool replay`: a navlog recording played onto real interfaces at its
// recorded pace, so that an unmodified navd in live mode runs against it
// (hardware in the loop). Which stream goes where follows the config's
// [*.device] sections (the recording's own, or another): the GPS receiver's
// and a serial fluxgate's bytes to a pty or tty, the ADC card's and a
// fluxgate ADC module's register blocks to a Modbus server (TCP on loopback
// or RTU over a pty), CAN frames to a SocketCAN interface. GPIO edges (the
// card's data-ready line, the receiver's PPS) are not played: that needs
// gpio-sim, which this tool does not drive; they are counted.
//
// Pacing: the recording's first record plays `delay_s` after run() starts,
// each other at its recorded offset divided by `speed`, on an absolute
// CLOCK_MONOTONIC timerfd deadline polled together with the Modbus servers'
// descriptors (one thread: a read is answered with the image of its moment).
// At the end it waits up to 1 s for the readers to take what is still in the
// ptys' lines (closing a pty drops it), then stops by itself.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "config/config_loader.h"
#include "drivers/navlog/navlog_reader.h"
#include "tools/replay/can_output.h"
#include "tools/replay/pacing.h"
#include "tools/replay/register_server.h"
#include "tools/replay/serial_output.h"

namespace navd::replay {

struct ReplayOptions {
  double speed = 1.0;
  double delay_s = 0.0;  // from run() to the first record: time to start navd
  SerialTarget gps;
  SerialTarget mag_serial;
  RegisterTarget imu_modbus;  // its unit is the config's
  RegisterTarget mag_modbus;
  std::string can_interface;  // empty: each device's configured interface
  // Called once, before the first record plays, with that record's recorded
  // time and the CLOCK_MONOTONIC instant it is due: the mapping between the
  // recording's clock and the host's, which a live navd's solutions carry.
  std::function<void(std::int64_t t_first_rec_ns, std::int64_t due_ns)> on_start;
};

struct StreamCounts {
  std::uint64_t played = 0, not_played = 0;
};

struct ReplayReport {
  PacingFigures pacing;  // of the played records
  std::uint64_t records = 0;
  std::map<std::uint16_t, StreamCounts> streams;
  bool interrupted = false;
  std::string text;  // per stream and the pacing, for the user
};

class Player {
 public:
  /// Creates every endpoint (pty, server, CAN socket). A CAN interface that
  /// cannot be opened is reported (warnings()) and its stream not played;
  /// anything else that fails throws std::runtime_error naming it.
  /// calibration_toml: the recording's (the card's serial number is served
  /// from it, since a recording need not hold a read of registers 0-1).
  Player(const NavdConfig& cfg, const std::string& calibration_toml, const ReplayOptions& options);
  ~Player();

  /// One line per stream: "stream 1 (gps): pty /dev/pts/4 (link /tmp/gps)".
  std::string endpoints() const;
  const std::string& warnings() const { return warnings_; }
  /// The Modbus server of a stream (nullptr when it has none).
  const RegisterServer* server(std::uint16_t stream) const;

  /// Plays every record left in the reader; returns early, interrupted, once
  /// stop_fd (an eventfd or signalfd; -1: none) becomes readable.
  ReplayReport run(drv::navlog::NavlogReader& reader, int stop_fd = -1);

 private:
  struct Stream {
    std::string role;
    std::unique_ptr<Output> out;
    RegisterServer* server = nullptr;
    std::string why_not;  // why it is not played, when out is null
  };
  void add_register(std::uint16_t stream, const std::string& role, RegisterTarget t, int unit);
  void add_can(std::uint16_t stream, const std::string& role, const std::string& interface);
  // Waits for the deadline, answering Modbus reads meanwhile; false when stopped.
  bool wait_until(std::int64_t deadline_ns, int stop_fd);
  std::string report_text(const ReplayReport& r) const;
  // After the last record: waits, at most 1 s and serving the Modbus
  // clients meanwhile, while bytes are left in the lines for their readers.
  void linger(int stop_fd);

  ReplayOptions options_;
  std::map<std::uint16_t, Stream> streams_;
  std::string warnings_;
  int timer_fd_ = -1;
  std::vector<pollfd> fds_;
};

}  // namespace navd::replay

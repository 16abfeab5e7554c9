// A tty through termios, in raw mode: the GPS receiver's line and the serial
// fluxgate's. Each read(2) becomes one SerialBytes record stamped with
// CLOCK_MONOTONIC just after the read returned. EOF or EIO on the tty (USB
// unplugged, pty master closed) is a disconnect: counted, the stream goes
// stale, and poll() reopens the same path on the reconnect backoff (a udev or
// test symlink may point at a new device by then). No threads: the caller's
// thread drives poll().
#pragma once

#include <termios.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/raw_record.h"
#include "drivers/transport/backoff.h"
#include "drivers/transport/io_status.h"
#include "drivers/transport/reconnector.h"
#include "drivers/serial_line.h"
#include "drivers/transport/stream_health.h"

namespace navd::drv {

struct SerialConfig {
  std::string path;  // /dev/ttyUSB0, /dev/serial/by-id/..., a pty
  SerialLine line;
  FlowControl flow = FlowControl::None;
  std::uint16_t stream = 1;                  // RawRecord::stream of what is read
  std::size_t read_size = 4096;              // most bytes one read(2) takes
  BackoffConfig reconnect;                   // reopen delays after a disconnect
  std::int64_t stale_after_ns = 2'000'000'000;  // silence after which the stream is stale
};

/// The parts of `want` a tty did not take, read back as `got` after
/// tcsetattr (which succeeds when any part was carried out): "" when all
/// were, else e.g. "parity, stop bits". A pseudo-terminal has no wire and
/// Linux fixes it at 8 data bits without parity: those two are not asked of it.
std::string termios_refused(const termios& want, const termios& got, bool pseudo_terminal);

class SerialPort {
 public:
  /// Validates the config (std::invalid_argument naming the path); does not open.
  SerialPort(const SerialConfig& cfg, RecordSink& sink);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  /// Opens and configures the tty; throws std::runtime_error
  /// "serial /dev/ttyUSB0: open: No such file or directory" (or tcsetattr, not a tty).
  void open();
  /// Closes; poll() then returns Closed and nothing is reopened.
  void close();
  bool is_open() const { return fd_ >= 0; }

  /// Waits up to timeout_ns for bytes and hands one read(2) to the sink (Ok).
  /// Timeout: nothing arrived (a quiet line is not an error: staleness tells).
  /// While the device is away, waits for the next reopen attempt instead.
  IoStatus poll(std::int64_t timeout_ns);
  /// Writes all of data (receiver configuration) within timeout_ns.
  IoStatus write(const std::uint8_t* data, std::size_t size, std::int64_t timeout_ns);
  /// Changes the rate now (baud hunting) and for every reopen. Throws
  /// std::invalid_argument for a non-standard rate; false (last_error says
  /// why) when the tty refuses it.
  bool set_baud(int baud);
  int baud() const { return line_.baud; }
  /// Whether the open device is a pseudo-terminal (tests, socat, ser2net).
  bool is_pty() const { return pty_; }

  const std::string& last_error() const { return last_error_; }
  const StreamHealth& health() const { return health_; }
  const Reconnector& reconnector() const { return reconnector_; }
  void visit_counters(const CounterVisitor& v) const { health_.visit_counters(v); }

 private:
  bool try_open();
  bool configure();
  IoStatus fail(const char* what, int err);

  SerialConfig cfg_;
  SerialLine line_;
  RecordSink& sink_;
  StreamHealth health_;
  Reconnector reconnector_;
  std::vector<std::uint8_t> buf_;
  std::string last_error_;
  int fd_ = -1;
  bool wanted_open_ = false;
  bool pty_ = false;
};

}  // namespace navd::drv

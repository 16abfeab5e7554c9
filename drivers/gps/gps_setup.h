// Receiver setup at start and baud hunting: pure logic; the serial line
// (termios, writing these bytes, switching the baud rate) is the transport's.
//
// u-blox (u-blox 8 / M8 Receiver Description, UBX-13003221): CFG-PRT sets the
// UART's protocols (in: UBX+NMEA; out: UBX for protocol ubx/auto, NMEA for
// nmea) keeping its baud rate, CFG-RATE the measurement rate (time reference
// GPS), CFG-MSG turns NAV-PVT on and the NMEA sentences off, or for protocol
// nmea GGA, RMC, VTG, GST, ZDA on.
// NovAtel (OEM7 Commands and Logs Reference): ASCII commands, one per line:
// "UNLOGALL <port>" then "LOG <port> BESTXYZB ONTIME <period>", or for
// protocol nmea the GPGGA, GPRMC, GPVTG, GPGST, GPZDA logs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "drivers/gps/gps_config.h"
#include "drivers/gps/gps_lexer.h"

namespace navd::drv::gps {

/// The UBX packets to write to a u-blox receiver, concatenated; line_baud is
/// the rate the line runs at (the hunter's current()), which CFG-PRT keeps.
std::vector<std::uint8_t> ublox_setup(const GpsDecoderConfig& c, int line_baud);
/// The NovAtel commands, each ending in CR LF, concatenated.
std::string novatel_setup(const GpsDecoderConfig& c);

/// Baud hunting in gpsd's manner: listen at a candidate rate for a window of
/// bytes; keep the rate once the lexer finds packets there, else try the
/// next one, cycling through the list. A kept rate is given up when a whole
/// window brings no packet but garbage (the receiver changed its rate).
class BaudHunter {
 public:
  enum class Verdict { Keep, TryNext };
  /// Bytes to listen to before judging; long enough for a whole NMEA cycle
  /// at the slowest rate listed and several sync attempts.
  static constexpr std::size_t kWindowBytes = 1024;

  /// Throws std::invalid_argument when bauds is empty.
  explicit BaudHunter(std::vector<int> bauds);

  int current() const { return bauds_[index_]; }
  bool locked() const { return locked_; }
  /// Judges a window: window = counters after it - counters before it.
  /// TryNext moves current() to the next rate.
  Verdict judge(const LexerCounters& window);

 private:
  std::vector<int> bauds_;
  std::size_t index_ = 0;
  bool locked_ = false;
};

}  // namespace navd::drv::gps

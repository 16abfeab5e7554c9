// The GPS receiver's driver: a termios serial port, the GPS decoder and, as
// gpsd does, baud hunting and optional receiver setup. Every read goes to the
// recorder (if any) and the decoder; after each window of bytes the hunter
// judges the lexer's counters and, while nothing decodes, moves the line to
// the next rate of [gps.device] hunt_bauds. Once locked, setup (when on)
// writes the u-blox packets or NovAtel commands for the messages and rate
// navd needs. A lost device is the serial port's business (reopen on the
// backoff); the decoder is told so that the next fix is flagged stale. No
// threads: the caller's thread calls poll().
#pragma once

#include <cstdint>

#include "drivers/decoding_sink.h"
#include "drivers/gps/gps_decoder.h"
#include "drivers/gps/gps_setup.h"
#include "drivers/transport/serial_port.h"

namespace navd::drv {

class GpsSerialDriver {
 public:
  /// The line starts at the hunter's first rate (hunt_bauds[0]) when hunting,
  /// at line.line.baud otherwise. Throws std::invalid_argument for a bad config.
  GpsSerialDriver(const SerialConfig& line, const gps::GpsDecoderConfig& gps, bool hunt,
                  SampleSink& out, RecordSink* recorder = nullptr);
  /// Opens the port (throws std::runtime_error naming it).
  void open();
  /// One read and its decoding; hunting and setup as described above.
  IoStatus poll(std::int64_t timeout_ns);

  int baud() const { return port_.baud(); }
  bool locked() const { return !hunt_ || hunter_.locked(); }
  bool setup_sent() const { return setup_sent_; }
  const gps::GpsDecoder& decoder() const { return decoder_; }
  /// For the caller's thread, the one that calls poll(): mark_stale.
  gps::GpsDecoder& decoder() { return decoder_; }
  const SerialPort& port() const { return port_; }

 private:
  void judge_window();
  void send_setup();

  gps::GpsDecoderConfig config_;
  bool hunt_;
  gps::GpsDecoder decoder_;
  DecodingSink joint_;
  SerialPort port_;
  gps::BaudHunter hunter_;
  gps::LexerCounters window_start_;
  std::uint64_t window_bytes_ = 0;
  bool setup_sent_ = false;
};

}  // namespace navd::drv

// Configuration of the GPS decoder (gps_decoder.h), receiver setup
// (gps_setup.h) and baud hunting; docs/gps.md explains each choice.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "drivers/gps/gps_epoch.h"

namespace navd::drv::gps {

struct GpsDecoderConfig {
  /// Which protocols the lexer accepts. auto: all three; when UBX or NovAtel
  /// navigation packets are seen, NMEA sentences no longer make epochs (a
  /// receiver printing both would otherwise give each epoch twice).
  GpsProtocol protocol = GpsProtocol::Auto;
  int leap_seconds = 18;  // GPS - UTC until the receiver says otherwise
  /// Shortest delay from the time of validity to the arrival of an epoch's
  /// last packet, used without PPS (gps_clock.h).
  double latency_s = 0.05;
  int clock_window = 32;  // epochs of the min filter without PPS
  /// Used where the protocol gives no accuracy (NMEA without GST).
  double default_sigma_h_m = 3.0;
  double default_sigma_up_m = 6.0;
  double default_sigma_v_mps = 0.2;
  GpsFix min_fix = GpsFix::Single;  // epochs of lower quality are counted, not handed on
  std::uint16_t gps_stream = 1;
  std::uint16_t pps_stream = 4;
  bool pps_rising = true;  // which edge of the PPS line is the top of the second

  // Serial line and receiver setup (used by the transport, not the decoder).
  std::vector<int> hunt_bauds = {115200, 9600, 38400, 57600, 230400, 19200, 4800};
  bool setup = false;
  double rate_hz = 10.0;           // measurement rate configured at setup
  int ubx_port = 1;                // u-blox UART number (CFG-PRT portID)
  std::string novatel_port = "COM1";
};

/// Throws std::invalid_argument naming the key and the accepted range.
void validate(const GpsDecoderConfig& c);

}  // namespace navd::drv::gps

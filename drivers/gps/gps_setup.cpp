#include "drivers/gps/gps_setup.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "drivers/byte_order.h"
#include "drivers/gps/gps_encode.h"
#include "drivers/gps/ubx_parse.h"

namespace navd::drv::gps {
namespace {

constexpr std::uint8_t kUbxClassCfg = 0x06, kCfgPrt = 0x00, kCfgMsg = 0x01, kCfgRate = 0x08;
constexpr std::uint8_t kUbxClassNmea = 0xF0;
// Standard NMEA message ids of u-blox: GGA GLL GSA GSV RMC VTG GST ZDA.
constexpr std::uint8_t kNmeaGga = 0x00, kNmeaGll = 0x01, kNmeaGsa = 0x02, kNmeaGsv = 0x03,
                       kNmeaRmc = 0x04, kNmeaVtg = 0x05, kNmeaGst = 0x07, kNmeaZda = 0x08;
constexpr std::uint16_t kProtoUbx = 0x01, kProtoNmea = 0x02;

void cfg_msg(std::uint8_t cls, std::uint8_t id, std::uint8_t rate, std::vector<std::uint8_t>& out) {
  const std::uint8_t p[3] = {cls, id, rate};
  append_ubx(kUbxClassCfg, kCfgMsg, p, sizeof p, out);
}

}  // namespace

std::vector<std::uint8_t> ublox_setup(const GpsDecoderConfig& c, int line_baud) {
  validate(c);
  if (line_baud <= 0) throw std::invalid_argument("ublox_setup: line_baud must be > 0");
  const bool nmea = c.protocol == GpsProtocol::Nmea;
  std::vector<std::uint8_t> out, p;
  // CFG-PRT for a UART: 8N1 (mode 0x8C0) at the line's present rate.
  p.push_back(static_cast<std::uint8_t>(c.ubx_port));
  p.push_back(0);
  put_le<std::uint16_t>(p, 0);  // txReady off
  put_le<std::uint32_t>(p, 0x000008C0);
  put_le<std::uint32_t>(p, static_cast<std::uint32_t>(line_baud));
  put_le<std::uint16_t>(p, kProtoUbx | kProtoNmea);
  put_le<std::uint16_t>(p, nmea ? kProtoNmea : kProtoUbx);
  put_le<std::uint16_t>(p, 0);  // flags
  put_le<std::uint16_t>(p, 0);  // reserved
  append_ubx(kUbxClassCfg, kCfgPrt, p.data(), p.size(), out);

  p.clear();
  put_le<std::uint16_t>(p, static_cast<std::uint16_t>(std::lround(1000.0 / c.rate_hz)));
  put_le<std::uint16_t>(p, 1);  // one navigation solution per measurement
  put_le<std::uint16_t>(p, 1);  // time reference: GPS
  append_ubx(kUbxClassCfg, kCfgRate, p.data(), p.size(), out);

  cfg_msg(kUbxClassNav, kUbxNavPvt, nmea ? 0 : 1, out);
  for (std::uint8_t id : {kNmeaGga, kNmeaRmc, kNmeaVtg, kNmeaGst, kNmeaZda}) {
    cfg_msg(kUbxClassNmea, id, nmea ? 1 : 0, out);
  }
  for (std::uint8_t id : {kNmeaGll, kNmeaGsa, kNmeaGsv}) cfg_msg(kUbxClassNmea, id, 0, out);
  return out;
}

std::string novatel_setup(const GpsDecoderConfig& c) {
  validate(c);
  char period[32];
  std::snprintf(period, sizeof period, "%g", 1.0 / c.rate_hz);
  const std::string port = c.novatel_port;
  std::string out = "UNLOGALL " + port + "\r\n";
  if (c.protocol == GpsProtocol::Nmea) {
    for (const char* log : {"GPGGA", "GPRMC", "GPVTG", "GPGST", "GPZDA"}) {
      out += "LOG " + port + " " + log + " ONTIME " + period + "\r\n";
    }
  } else {
    out += "LOG " + port + " BESTXYZB ONTIME " + period + "\r\n";
  }
  return out;
}

BaudHunter::BaudHunter(std::vector<int> bauds) : bauds_(std::move(bauds)) {
  if (bauds_.empty()) throw std::invalid_argument("BaudHunter: no baud rate to try");
}

BaudHunter::Verdict BaudHunter::judge(const LexerCounters& w) {
  // One packet with a verified checksum is proof: noise at a wrong rate
  // passes a checksum about once in 2^8 (NMEA) to 2^32 (NovAtel) attempts,
  // and needs the framing too. Two are asked for when hunting, so one NMEA
  // fluke cannot lock a wrong rate.
  const std::uint64_t packets = w.packets();
  if (locked_ ? packets > 0 || w.garbage_bytes == 0 : packets >= 2) {
    locked_ = true;
    return Verdict::Keep;
  }
  locked_ = false;
  index_ = (index_ + 1) % bauds_.size();
  return Verdict::TryNext;
}

}  // namespace navd::drv::gps

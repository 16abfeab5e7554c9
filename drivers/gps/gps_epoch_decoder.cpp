#include "drivers/gps/gps_epoch_decoder.h"

namespace navd::drv::gps {
namespace {

LexerProtocols accepted(GpsProtocol p) {
  LexerProtocols a;
  if (p == GpsProtocol::Auto) return a;
  a.nmea = p == GpsProtocol::Nmea;
  a.ubx = p == GpsProtocol::Ubx;
  a.novatel = p == GpsProtocol::Novatel;
  return a;
}

}  // namespace

GpsEpochDecoder::GpsEpochDecoder(GpsProtocol protocol, int leap_s)
    : lexer_(accepted(protocol)), assembler_(leap_s, protocol != GpsProtocol::Auto) {}

void GpsEpochDecoder::feed(const std::uint8_t* data, std::size_t n, std::int64_t t_rx_ns,
                           EpochSink& out) {
  while (n > 0) {
    const std::size_t k = lexer_.push(data, n);
    data += k;
    n -= k;
    drain(t_rx_ns, out);
  }
}

void GpsEpochDecoder::finish(std::int64_t t_rx_ns, EpochSink& out) {
  lexer_.end_of_input();
  drain(t_rx_ns, out);
  assembler_.flush(out);
}

void GpsEpochDecoder::drain(std::int64_t t_rx_ns, EpochSink& out) {
  Packet p;
  while (lexer_.next(p)) dispatch(p, t_rx_ns, out);
}

void GpsEpochDecoder::dispatch(const Packet& p, std::int64_t t_rx_ns, EpochSink& out) {
  switch (p.type) {
    case PacketType::Nmea:
      if (parse_nmea(p.data, p.size, nmea_)) {
        ++parse_.nmea_used;
        assembler_.add(nmea_, t_rx_ns, out);
        return;
      }
      break;
    case PacketType::Ubx:
      if (parse_nav_pvt(p.data, p.size, pvt_)) {
        ++parse_.ubx_used;
        assembler_.add(pvt_, t_rx_ns, out);
        return;
      }
      if (parse_nav_sol(p.data, p.size, sol_)) {
        ++parse_.ubx_used;
        assembler_.add(sol_, t_rx_ns, out);
        return;
      }
      if (parse_nav_posllh(p.data, p.size, posllh_)) {
        ++parse_.ubx_used;
        assembler_.add(posllh_, t_rx_ns, out);
        return;
      }
      break;
    case PacketType::Novatel:
      if (parse_bestxyzb(p.data, p.size, bestxyz_)) {
        ++parse_.novatel_used;
        assembler_.add(bestxyz_, t_rx_ns, out);
        return;
      }
      break;
  }
  ++parse_.unparsed;
}

}  // namespace navd::drv::gps

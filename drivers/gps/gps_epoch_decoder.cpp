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
  while (lexer_.next(p)) {
    const bool used = dispatch(p, t_rx_ns, out);
    if (!used) ++parse_.unparsed;
    tally_.count(p, used);
  }
}

bool GpsEpochDecoder::dispatch(const Packet& p, std::int64_t t_rx_ns, EpochSink& out) {
  switch (p.type) {
    case PacketType::Nmea:
      if (!parse_nmea(p.data, p.size, nmea_)) return false;
      ++parse_.nmea_used;
      assembler_.add(nmea_, t_rx_ns, out);
      return true;
    case PacketType::Ubx:
      if (!dispatch_ubx(p, t_rx_ns, out)) return false;
      ++parse_.ubx_used;
      return true;
    case PacketType::Novatel:
      if (!parse_bestxyzb(p.data, p.size, bestxyz_)) return false;
      ++parse_.novatel_used;
      assembler_.add(bestxyz_, t_rx_ns, out);
      return true;
  }
  return false;
}

bool GpsEpochDecoder::dispatch_ubx(const Packet& p, std::int64_t t_rx_ns, EpochSink& out) {
  // Each parser rejects other classes and ids at once.
  if (parse_nav_pvt(p.data, p.size, pvt_)) {
    assembler_.add(pvt_, t_rx_ns, out);
  } else if (parse_hnr_pvt(p.data, p.size, hnr_)) {
    assembler_.add(hnr_, t_rx_ns, out);
  } else if (parse_nav_sol(p.data, p.size, sol_)) {
    assembler_.add(sol_, t_rx_ns, out);
  } else if (parse_nav_posllh(p.data, p.size, posllh_)) {
    assembler_.add(posllh_, t_rx_ns, out);
  } else if (parse_nav_timegps(p.data, p.size, timegps_)) {
    assembler_.add(timegps_, t_rx_ns, out);
  } else if (parse_nav_timeutc(p.data, p.size, timeutc_)) {
    assembler_.add(timeutc_, t_rx_ns, out);
  } else {
    return false;
  }
  return true;
}

}  // namespace navd::drv::gps

// Receiver bytes to navigation epochs: the lexer (gps_lexer.h), the
// protocol parsers and the epoch assembler (gps_assembler.h) in one object.
// What `navtool decode` runs and what GpsDecoder wraps with the clock.
#pragma once

#include <cstddef>
#include <cstdint>

#include "drivers/gps/gps_assembler.h"
#include "drivers/gps/gps_lexer.h"
#include "drivers/gps/gps_tally.h"

namespace navd::drv::gps {

struct ParseCounters {
  std::uint64_t nmea_used = 0, ubx_used = 0, novatel_used = 0;  // packets that fed an epoch
  std::uint64_t unparsed = 0;  // valid packets of other types or with malformed fields
};

class GpsEpochDecoder {
 public:
  /// protocol: which packets the lexer accepts (Auto: all); leap_s until the
  /// receiver gives it.
  GpsEpochDecoder(GpsProtocol protocol, int leap_s);

  /// Decodes bytes read at t_rx_ns (monotonic), handing on completed epochs.
  void feed(const std::uint8_t* data, std::size_t n, std::int64_t t_rx_ns, EpochSink& out);
  /// End of input: abandons an incomplete packet (its bytes are rescanned)
  /// and hands on the open epochs.
  void finish(std::int64_t t_rx_ns, EpochSink& out);
  /// The line lost contact: the packet in progress cannot be completed by
  /// later bytes; its bytes are rescanned at the next feed.
  void abandon_packet() { lexer_.abandon(); }

  const LexerCounters& lexer_counters() const { return lexer_.counters(); }
  const ParseCounters& parse_counters() const { return parse_; }
  const AssemblerCounters& assembler_counters() const { return assembler_.counters(); }
  const PacketTally& tally() const { return tally_; }

 private:
  void drain(std::int64_t t_rx_ns, EpochSink& out);
  bool dispatch(const Packet& p, std::int64_t t_rx_ns, EpochSink& out);
  bool dispatch_ubx(const Packet& p, std::int64_t t_rx_ns, EpochSink& out);

  PacketLexer lexer_;
  EpochAssembler assembler_;
  ParseCounters parse_;
  PacketTally tally_;
  // Parsed messages live here, not on the stack of each call: no per-packet setup cost.
  NmeaSentence nmea_;
  UbxNavPvt pvt_;
  UbxNavSol sol_;
  UbxNavPosllh posllh_;
  UbxHnrPvt hnr_;
  UbxNavTimegps timegps_;
  UbxNavTimeutc timeutc_;
  NovatelBestxyz bestxyz_;
};

}  // namespace navd::drv::gps

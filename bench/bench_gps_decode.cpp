// GPS decoding throughput (docs/gps.md): lexer + parsers + epoch assembler
// on 10 Hz streams of each protocol, the same with each epoch written as
// navtool decode's JSON line, the lexer alone, and a stream of false
// maximum-length UBX headers (the worst case of resynchronisation), in bytes/s.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "drivers/gps/gps_encode.h"
#include "drivers/gps/gps_epoch_decoder.h"
#include "drivers/gps/gps_json.h"
#include "drivers/gps/gps_time.h"

namespace {

namespace gps = navd::drv::gps;

struct CountingSink : gps::EpochSink {
  std::size_t n = 0;
  void epoch(const gps::GpsEpoch&) override { ++n; }
};

// What navtool decode does with each epoch, short of the write(2).
struct JsonSink : gps::EpochSink {
  std::size_t n = 0;
  char line[gps::kMaxTpvChars];
  void epoch(const gps::GpsEpoch& e) override { n += gps::format_tpv(e, line); }
};

// About 1 MB of a receiver's output: 10 Hz epochs along a straight drive.
std::vector<std::uint8_t> stream(gps::GpsProtocol p) {
  gps::GpsEpoch e;
  e.gps_ns = gps::gps_from_week_tow(2449, 295248000LL * 1000000);
  e.h_m = 300.0;
  e.alt_msl_m = 252.0;
  e.fix = navd::GpsFix::RtkFixed;
  e.num_sv = 18;
  e.hdop = 0.7;
  e.pdop = 1.3;
  e.sigma_r_n_m = Eigen::Vector3d(0.02, 0.02, 0.04);
  e.sigma_v_mps = 0.03;
  e.v_ne_mps = Eigen::Vector2d(12.0, 9.0);
  e.v_d_mps = 0.1;
  std::vector<std::uint8_t> out;
  for (int k = 0; out.size() < (1u << 20); ++k) {
    e.lat_rad = 0.8 + 1e-7 * k;
    e.lon_rad = 0.2 + 1.5e-7 * k;
    gps::encode_epoch(p, e, out);
    e.gps_ns += 100000000;
  }
  return out;
}

// Repeated headers announcing the longest packet (UBX: 4088 payload bytes;
// NovAtel: 4064 message bytes), none of them real.
std::vector<std::uint8_t> false_headers(gps::GpsProtocol p) {
  const std::vector<std::uint8_t> ubx{0xB5, 0x62, 0x01, 0x07, 0xF8, 0x0F};
  const std::vector<std::uint8_t> novatel{0xAA, 0x44, 0x12, 0x1C, 0xF1,
                                          0x00, 0x00, 0x20, 0xE0, 0x0F};
  const std::vector<std::uint8_t>& h = p == gps::GpsProtocol::Ubx ? ubx : novatel;
  std::vector<std::uint8_t> out;
  while (out.size() < (1u << 20)) out.insert(out.end(), h.begin(), h.end());
  return out;
}

template <class Sink>
void run(benchmark::State& state, const std::vector<std::uint8_t>& bytes, gps::GpsProtocol p) {
  Sink sink;
  for (auto _ : state) {
    gps::GpsEpochDecoder dec(p, 18);
    for (std::size_t i = 0; i < bytes.size(); i += 4096) {
      dec.feed(bytes.data() + i, std::min<std::size_t>(4096, bytes.size() - i), 0, sink);
    }
    dec.finish(0, sink);
    benchmark::DoNotOptimize(sink.n);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}

void decode(benchmark::State& state, gps::GpsProtocol p) {
  run<CountingSink>(state, stream(p), p);
}
void decode_json(benchmark::State& state, gps::GpsProtocol p) {
  run<JsonSink>(state, stream(p), gps::GpsProtocol::Auto);
}
void decode_false_headers(benchmark::State& state, gps::GpsProtocol p) {
  run<CountingSink>(state, false_headers(p), gps::GpsProtocol::Auto);
}

void lex(benchmark::State& state, gps::GpsProtocol p) {
  const std::vector<std::uint8_t> bytes = stream(p);
  std::size_t packets = 0;
  for (auto _ : state) {
    gps::PacketLexer lexer;
    gps::Packet pk;
    for (std::size_t i = 0; i < bytes.size();) {
      i += lexer.push(bytes.data() + i, bytes.size() - i);
      while (lexer.next(pk)) ++packets;
    }
    benchmark::DoNotOptimize(packets);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}

BENCHMARK_CAPTURE(decode, nmea, gps::GpsProtocol::Nmea)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(decode, ubx, gps::GpsProtocol::Ubx)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(decode, novatel, gps::GpsProtocol::Novatel)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(decode_json, nmea, gps::GpsProtocol::Nmea)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(decode_json, ubx, gps::GpsProtocol::Ubx)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(decode_json, novatel, gps::GpsProtocol::Novatel)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(decode_false_headers, ubx, gps::GpsProtocol::Ubx)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(decode_false_headers, novatel, gps::GpsProtocol::Novatel)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(lex, nmea, gps::GpsProtocol::Nmea)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(lex, ubx, gps::GpsProtocol::Ubx)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(lex, novatel, gps::GpsProtocol::Novatel)->Unit(benchmark::kMillisecond);

}  // namespace

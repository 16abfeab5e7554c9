// Decoding throughput of the serial fluxgate's $MAGXYZ frames
// (drivers/mag/mag_serial.h) in bytes per second, fed in reads of the
// argument's size (64: about one frame per read, as a tty at 115200 baud
// delivers them; 4096: a navlog replay). Target: >= 50 MB/s
// (docs/drivers_mag.md gives the figures). A frame every 10th read is
// corrupted, so the resynchronisation path is in the figure too.
#include <benchmark/benchmark.h>

#include <random>

#include "drivers/mag/mag_encode.h"
#include "drivers/mag/mag_serial.h"

namespace navd::drv {
namespace {

struct CountingSink : SampleSink {
  std::uint64_t n = 0;
  double sum = 0;
  void mag(const MagReading& r) override {
    ++n;
    sum += r.payload.B_m_nT.x();
  }
};

std::vector<std::uint8_t> frames(int n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-60000.0, 60000.0);
  std::vector<std::uint8_t> all, one;
  for (int i = 0; i < n; ++i) {
    encode_mag_ascii(Eigen::Vector3d(u(rng), u(rng), u(rng)), static_cast<std::uint16_t>(i), 21.5,
                     one);
    if (i % 10 == 9) one[12] ^= 0x04;  // a checksum error
    all.insert(all.end(), one.begin(), one.end());
  }
  return all;
}

void BM_MagAsciiDecode(benchmark::State& state) {
  const std::vector<std::uint8_t> bytes = frames(20000);
  const auto chunk = static_cast<std::size_t>(state.range(0));
  MagDecoderConfig c;
  c.transport = MagTransport::Serial;
  SerialMagDecoder d(c);
  CountingSink sink;
  std::int64_t t_ns = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < bytes.size(); i += chunk) {
      const RawRecord r{c.stream, RecordKind::SerialBytes, t_ns += 1000, bytes.data() + i,
                        std::min(chunk, bytes.size() - i)};
      d.feed(r, sink);
    }
  }
  benchmark::DoNotOptimize(sink.sum);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(sink.n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MagAsciiDecode)->Arg(64)->Arg(4096);

}  // namespace
}  // namespace navd::drv

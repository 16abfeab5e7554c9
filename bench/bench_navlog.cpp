// navlog write and read throughput (docs/navlog.md) for a typical recording:
// per second 200 Modbus blocks of 120 registers (the IMU ADC card), 10 GPS
// serial chunks (GGA + RMC + GST), 50 magnetometer ASCII frames. Bytes are
// file bytes; items are records.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "drivers/navlog/navlog_reader.h"
#include "drivers/navlog/navlog_writer.h"

namespace navd::bench {
namespace {

namespace nl = drv::navlog;

struct Rec {
  drv::RecordKind kind;
  std::uint16_t stream;
  std::int64_t dt_ns;  // within the second
  std::vector<std::uint8_t> bytes;
};

// One second of the mix, in time order.
std::vector<Rec> one_second() {
  const std::string gps =
      "$GPGGA,123519.00,4807.0380000,N,01131.0000000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n"
      "$GPRMC,123519.00,A,4807.0380000,N,01131.0000000,E,022.4,084.4,230394,003.1,W*6A\r\n"
      "$GPGST,123519.00,0.006,0.023,0.020,273.6,0.023,0.020,0.031*6A\r\n";
  const std::string mag = "$MAG,+18234.5,-1023.7,+44120.9*5C\r\n";
  std::vector<std::uint16_t> regs(120);
  for (std::size_t i = 0; i < regs.size(); ++i)
    regs[i] = static_cast<std::uint16_t>(30000 + 97 * i);
  std::vector<Rec> v;
  for (int k = 0; k < 200; ++k) {
    Rec r{drv::RecordKind::ModbusRegisters, 0, k * 5'000'000LL, {}};
    drv::encode_modbus(4, 1, 2, regs.data(), regs.size(), r.bytes);
    v.push_back(std::move(r));
    if (k % 4 == 1)
      v.push_back({drv::RecordKind::SerialBytes, 2, k * 5'000'000LL + 1'000'000,
                   std::vector<std::uint8_t>(mag.begin(), mag.end())});
    if (k % 20 == 2)
      v.push_back({drv::RecordKind::SerialBytes, 1, k * 5'000'000LL + 2'000'000,
                   std::vector<std::uint8_t>(gps.begin(), gps.end())});
  }
  return v;
}

std::size_t file_bytes(const std::vector<Rec>& sec) {
  std::size_t n = 0;
  for (const Rec& r : sec) n += nl::kRecordOverheadBytes + r.bytes.size();
  return n;
}

void write_second(nl::NavlogWriter& w, const std::vector<Rec>& sec, std::int64_t t0_ns) {
  for (const Rec& r : sec)
    w.record({r.stream, r.kind, t0_ns + r.dt_ns, r.bytes.data(), r.bytes.size()});
}

nl::Header header() {
  return nl::make_header("bench_navlog", std::string(4000, '#'), std::string(2000, '#'));
}

// The writer's own cost: encoding, CRC, buffering, write(2) (to /dev/null,
// so no disk), flushing every 100 ms of record time.
void BM_NavlogWrite(benchmark::State& state) {
  const std::vector<Rec> sec = one_second();
  auto w = nl::NavlogWriter::create("/dev/null", header());
  std::int64_t t0 = 0;
  for (auto _ : state) {
    write_second(*w, sec, t0);
    t0 += 1'000'000'000;
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * file_bytes(sec)));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * sec.size()));
}

// Reading back a one-minute recording: every CRC verified, every record viewed.
void read_bench(benchmark::State& state, bool from_file) {
  const std::vector<Rec> sec = one_second();
  const std::string path = "/tmp/bench_navlog_" + std::to_string(::getpid()) + ".navlog";
  {
    auto w = nl::NavlogWriter::create(path, header());
    for (int s = 0; s < 60; ++s) write_second(*w, sec, s * 1'000'000'000LL);
  }
  std::vector<std::uint8_t> bytes;
  if (!from_file) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    for (int c; (c = std::fgetc(f)) != EOF;) bytes.push_back(static_cast<std::uint8_t>(c));
    std::fclose(f);
  }
  std::uint64_t records = 0, total = 0;
  for (auto _ : state) {
    nl::NavlogReader rd = from_file ? nl::NavlogReader::open(path)
                                    : nl::NavlogReader::from_memory(bytes.data(), bytes.size());
    std::uint64_t sum = 0;
    for (drv::RawRecord r; rd.next(r);) sum += r.size;
    benchmark::DoNotOptimize(sum);
    records += rd.stats().records;
    total += rd.tail().offset - rd.header_bytes();
  }
  std::remove(path.c_str());
  state.SetBytesProcessed(static_cast<std::int64_t>(total));
  state.SetItemsProcessed(static_cast<std::int64_t>(records));
}

void BM_NavlogReadMemory(benchmark::State& state) { read_bench(state, false); }
void BM_NavlogReadFile(benchmark::State& state) { read_bench(state, true); }

}  // namespace

BENCHMARK(BM_NavlogWrite);
BENCHMARK(BM_NavlogReadMemory);
BENCHMARK(BM_NavlogReadFile);

}  // namespace navd::bench

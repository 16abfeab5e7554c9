#include "tests/navlog/navlog_test_util.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <iterator>

#include "drivers/navlog/navlog_format.h"

namespace navd::test {

using drv::RecordKind;

void PrintTo(const OwnedRecord& r, std::ostream* os) {
  *os << "{stream " << r.stream << ", kind " << static_cast<int>(r.kind) << ", t_ns " << r.t_ns
      << ", " << r.bytes.size() << " bytes}";
}

OwnedRecord own(const drv::RawRecord& r) {
  return {r.stream, r.kind, r.t_ns, std::vector<std::uint8_t>(r.data, r.data + r.size)};
}

OwnedRecord serial(std::uint16_t stream, std::int64_t t_ns, const std::string& text) {
  return {stream, RecordKind::SerialBytes, t_ns,
          std::vector<std::uint8_t>(text.begin(), text.end())};
}

OwnedRecord modbus(std::uint16_t stream, std::int64_t t_ns, std::size_t count,
                   std::uint16_t first) {
  std::vector<std::uint16_t> regs(count);
  for (std::size_t i = 0; i < count; ++i) regs[i] = static_cast<std::uint16_t>(first + 257 * i);
  OwnedRecord r{stream, RecordKind::ModbusRegisters, t_ns, {}};
  drv::encode_modbus(4, 1, 2, regs.data(), count, r.bytes);
  return r;
}

OwnedRecord can(std::uint16_t stream, std::int64_t t_ns, std::uint32_t id, std::uint8_t length) {
  std::vector<std::uint8_t> data(length);
  for (std::uint8_t i = 0; i < length; ++i) data[i] = static_cast<std::uint8_t>(0xa0 + i);
  OwnedRecord r{stream, RecordKind::CanFrame, t_ns, {}};
  drv::encode_can(id, data.data(), length, 0, r.bytes);
  return r;
}

OwnedRecord gpio(std::uint16_t stream, std::int64_t t_ns, std::uint32_t line, bool rising) {
  OwnedRecord r{stream, RecordKind::GpioEdge, t_ns, {}};
  drv::encode_gpio(line, rising, r.bytes);
  return r;
}

std::vector<OwnedRecord> every_kind() {
  std::string binary;
  for (int c = 0; c < 256; ++c) binary += static_cast<char>(c);
  return {
      serial(1, 1'000'000'000,
             "$GPGGA,123519,4807.0380000,N,01131.0000000,E,1,08,0.9,545.4,M,46.9,M,,*47\r\n"),
      modbus(0, 1'005'000'000, 120, 32768),
      can(2, 1'006'000'000, 0x123, 8),
      gpio(3, 1'007'000'000, 17, true),
      serial(1, 1'010'000'000, ""),
      serial(65535, -5, binary),
      can(2, 1'011'000'000, 0x80000000u | 0x1abcdef, 64),
      gpio(4, 1'012'000'000, 0, false),
      modbus(0, INT64_MAX, 0, 0),
      can(2, INT64_MIN, 0x7ff, 0),
  };
}

drv::navlog::Header test_header() {
  drv::navlog::Header h;
  h.created_unix_ns = 1'750'000'000'123'456'789;
  h.created_monotonic_ns = 987'654'321;
  h.creator = "navlog test";
  h.config_toml = "[imu]\ntransport = \"modbus-tcp\"\nhost = \"127.0.0.1\"\n";
  h.calibration_toml = "[device]\nserial = 4711\n# \xc2\xb5g\n";
  return h;
}

std::vector<std::uint8_t> encode_file(const drv::navlog::Header& h,
                                      const std::vector<OwnedRecord>& records,
                                      std::vector<std::size_t>* ends) {
  std::vector<std::uint8_t> out;
  drv::navlog::encode_header(h, out);
  for (const OwnedRecord& r : records) {
    const std::size_t at = out.size();
    out.resize(at + drv::navlog::encoded_size(r.view()));
    drv::navlog::encode_record(r.view(), out.data() + at);
    if (ends) ends->push_back(out.size());
  }
  return out;
}

std::vector<OwnedRecord> read_all(drv::navlog::NavlogReader& rd) {
  std::vector<OwnedRecord> v;
  for (drv::RawRecord r; rd.next(r);) v.push_back(own(r));
  return v;
}

TempDir::TempDir() {
  static std::atomic<int> n{0};
  dir_ = std::filesystem::temp_directory_path() /
         ("navlog_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
  std::filesystem::create_directories(dir_);
}

TempDir::~TempDir() { std::filesystem::remove_all(dir_); }

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

}  // namespace navd::test

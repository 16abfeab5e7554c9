// Records that own their bytes, a navlog built in memory, and a temporary
// directory: shared by the navlog tests.
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "drivers/navlog/navlog_reader.h"
#include "drivers/raw_record.h"

namespace navd::test {

struct OwnedRecord {
  std::uint16_t stream = 0;
  drv::RecordKind kind = drv::RecordKind::SerialBytes;
  std::int64_t t_ns = 0;
  std::vector<std::uint8_t> bytes;

  drv::RawRecord view() const { return {stream, kind, t_ns, bytes.data(), bytes.size()}; }
  bool operator==(const OwnedRecord& o) const {
    return stream == o.stream && kind == o.kind && t_ns == o.t_ns && bytes == o.bytes;
  }
};
void PrintTo(const OwnedRecord& r, std::ostream* os);

OwnedRecord own(const drv::RawRecord& r);
OwnedRecord serial(std::uint16_t stream, std::int64_t t_ns, const std::string& text);
OwnedRecord modbus(std::uint16_t stream, std::int64_t t_ns, std::size_t count, std::uint16_t first);
OwnedRecord can(std::uint16_t stream, std::int64_t t_ns, std::uint32_t id, std::uint8_t length);
OwnedRecord gpio(std::uint16_t stream, std::int64_t t_ns, std::uint32_t line, bool rising);

/// Several records of every kind, with edge cases (empty payload, stream
/// 65535, negative and large times, CAN FD, extended ids, falling edges).
std::vector<OwnedRecord> every_kind();

drv::navlog::Header test_header();

/// The navlog file of `records`; `ends` receives each record's end offset.
std::vector<std::uint8_t> encode_file(const drv::navlog::Header& h,
                                      const std::vector<OwnedRecord>& records,
                                      std::vector<std::size_t>* ends = nullptr);

std::vector<OwnedRecord> read_all(drv::navlog::NavlogReader& rd);

/// A fresh directory under the system temporary directory, removed at exit.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

std::vector<std::uint8_t> read_bytes(const std::string& path);
void write_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes);

}  // namespace navd::test

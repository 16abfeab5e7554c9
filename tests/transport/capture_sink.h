// A RecordSink that keeps a copy of every record, for exact checks.
#pragma once

#include <cstdint>
#include <vector>

#include "drivers/raw_record.h"

namespace navd::test {

struct CapturedRecord {
  std::uint16_t stream = 0;
  drv::RecordKind kind = drv::RecordKind::SerialBytes;
  std::int64_t t_ns = 0;
  std::vector<std::uint8_t> bytes;
  drv::RawRecord view() const { return {stream, kind, t_ns, bytes.data(), bytes.size()}; }
};

class CaptureSink : public drv::RecordSink {
 public:
  void record(const drv::RawRecord& r) override {
    records.push_back({r.stream, r.kind, r.t_ns, std::vector<std::uint8_t>(r.data, r.data + r.size)});
  }
  std::vector<CapturedRecord> records;
};

}  // namespace navd::test

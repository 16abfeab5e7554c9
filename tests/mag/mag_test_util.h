// Shared by the fluxgate decoder tests: a sink that keeps what comes out and
// the decoder's counters as a map.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "drivers/decoder.h"

namespace navd::drv::test {

struct MagCollector : SampleSink {
  std::vector<MagReading> out;
  void mag(const MagReading& r) override { out.push_back(r); }
};

/// The decoder's non-zero counters.
inline std::map<std::string, std::uint64_t> nonzero_counters(const Decoder& d) {
  std::map<std::string, std::uint64_t> m;
  d.visit_counters([&](const char* name, std::uint64_t v) {
    if (v != 0) m[name] = v;
  });
  return m;
}

inline RawRecord record(std::uint16_t stream, RecordKind kind, std::int64_t t_ns,
                        const std::vector<std::uint8_t>& bytes) {
  return RawRecord{stream, kind, t_ns, bytes.data(), bytes.size()};
}

}  // namespace navd::drv::test

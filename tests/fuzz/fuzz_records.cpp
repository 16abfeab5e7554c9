#include "tests/fuzz/fuzz_records.h"

#include <algorithm>

namespace navd::fuzz {

std::vector<Record> read_records(Input& in) {
  std::vector<Record> v;
  std::int64_t t = kFirstRecordNs;
  while (in.left() > 0) {
    Record r;
    r.kind = static_cast<drv::RecordKind>(1 + in.u8() % 4);
    r.stream = in.u8();
    t += static_cast<std::int16_t>(in.u16()) * kStepNs;
    r.t_ns = t;
    std::size_t got = 0;
    const std::uint8_t* p = in.take(in.u8(), got);
    r.bytes.assign(p, p + got);
    v.push_back(std::move(r));
  }
  return v;
}

std::int64_t append_record(const drv::RawRecord& r, std::int64_t prev_t_ns, std::vector<std::uint8_t>& out) {
  const std::int64_t step = std::clamp<std::int64_t>((r.t_ns - prev_t_ns) / kStepNs, INT16_MIN, INT16_MAX);
  const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(step));
  const std::size_t n = std::min<std::size_t>(r.size, 255);
  out.push_back(static_cast<std::uint8_t>(static_cast<int>(r.kind) - 1));
  out.push_back(static_cast<std::uint8_t>(r.stream));
  out.push_back(static_cast<std::uint8_t>(u & 0xFF));
  out.push_back(static_cast<std::uint8_t>(u >> 8));
  out.push_back(static_cast<std::uint8_t>(n));
  out.insert(out.end(), r.data, r.data + n);
  return prev_t_ns + step * kStepNs;
}

}  // namespace navd::fuzz

// A stream of RawRecords as fuzz input, for the targets of record decoders
// and the navlog: per record u8 kind (1 + k % 4), u8 stream, i16 time step
// (10 us units: records may go back in time, as a hostile file's do), u8
// payload length, payload. The seed writer encodes real records the same way.
#pragma once

#include <cstdint>
#include <vector>

#include "drivers/raw_record.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/navlog/navlog_test_util.h"

namespace navd::fuzz {

using Record = test::OwnedRecord;

constexpr std::int64_t kFirstRecordNs = 1'000'000'000;
constexpr std::int64_t kStepNs = 10'000;

/// Every record of the rest of `in`.
std::vector<Record> read_records(Input& in);

/// Appends r's encoding; its time step from `prev_t_ns` is clamped to the
/// i16 range of the format and its payload to 255 bytes. Returns the record
/// time read_records() will give it (the next call's prev_t_ns).
std::int64_t append_record(const drv::RawRecord& r, std::int64_t prev_t_ns, std::vector<std::uint8_t>& out);

}  // namespace navd::fuzz

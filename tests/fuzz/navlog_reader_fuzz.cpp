// The navlog reader (drivers/navlog/navlog_reader.h) on a hostile file: any
// bytes, which must either be refused at the header with a NavlogError or be
// read to the end without throwing. Invariants: every record returned is
// the one the file holds at record_offset() (re-encoding it gives those
// bytes), offsets increase, and the file is accounted for byte by byte:
// header + records + skipped damage + torn tail = file size.
#include <cstring>
#include <vector>

#include "drivers/navlog/navlog_reader.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace nl = navd::drv::navlog;
  std::optional<nl::NavlogReader> reader;
  try {
    reader.emplace(nl::NavlogReader::from_memory(data, size));
  } catch (const nl::NavlogError&) {
    return 0;
  }
  FUZZ_CHECK(reader->header_bytes() <= size);
  std::uint64_t in_records = 0, count = 0, last_end = reader->header_bytes();
  std::vector<std::uint8_t> again;
  navd::drv::RawRecord r;
  while (reader->next(r)) {
    const std::uint64_t at = reader->record_offset();
    FUZZ_CHECK(at >= last_end && r.size <= nl::kMaxPayloadBytes);
    again.resize(nl::encoded_size(r));
    nl::encode_record(r, again.data());
    FUZZ_CHECK(at + again.size() <= size && std::memcmp(data + at, again.data(), again.size()) == 0);
    last_end = at + again.size();
    in_records += again.size();
    ++count;
  }
  const nl::ReaderStats& s = reader->stats();
  const nl::TailState& t = reader->tail();
  FUZZ_CHECK(reader->at_end() && s.records == count);
  FUZZ_CHECK(t.offset + t.bytes_lost == size && (t.torn || t.bytes_lost == 0));
  FUZZ_CHECK(reader->header_bytes() + in_records + s.bytes_skipped + t.bytes_lost == size);
  return 0;
}

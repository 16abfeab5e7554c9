// The navlog written and read back (docs/navlog.md's promise): records
// encoded after a header, the file then cut (a crash's torn tail) and one
// byte damaged. Invariants: the records that end before the first damaged
// byte come back first, equal to what was written; an undamaged file gives
// back every record and no torn tail.
// Input: u16 cut (bytes after the header kept; 0xFFFF: no cut), u16
// damaged byte (after the header), u8 xor mask (0: none), then records
// (fuzz_records.h).
#include <algorithm>
#include <vector>

#include "drivers/navlog/navlog_reader.h"
#include "tests/fuzz/fuzz_records.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace nl = navd::drv::navlog;
  navd::fuzz::Input in(data, size);
  const std::uint16_t cut = in.u16(), flip_at = in.u16();
  const std::uint8_t flip = in.u8();
  const std::vector<navd::fuzz::Record> written = navd::fuzz::read_records(in);

  nl::Header h;
  h.creator = "fuzz_navlog_roundtrip";
  h.config_toml = "[imu]\n";
  std::vector<std::uint8_t> file;
  nl::encode_header(h, file);
  const std::size_t header = file.size();
  std::vector<std::size_t> ends;
  for (const navd::fuzz::Record& r : written) {
    const std::size_t at = file.size();
    file.resize(at + nl::encoded_size(r.view()));
    nl::encode_record(r.view(), file.data() + at);
    ends.push_back(file.size());
  }
  std::size_t intact = file.size();
  if (cut != 0xFFFF && header + cut < file.size()) {
    file.resize(header + cut);
    intact = file.size();
  }
  if (flip != 0 && header + flip_at < file.size()) {
    file[header + flip_at] ^= flip;
    intact = std::min(intact, header + flip_at);
  }
  const std::size_t n_intact = std::upper_bound(ends.begin(), ends.end(), intact) - ends.begin();

  nl::NavlogReader reader = nl::NavlogReader::from_memory(file.data(), file.size());
  navd::drv::RawRecord r;
  std::size_t k = 0;
  for (; k < n_intact && reader.next(r); ++k) {
    FUZZ_CHECK((navd::fuzz::Record{r.stream, r.kind, r.t_ns, {r.data, r.data + r.size}}) == written[k]);
  }
  FUZZ_CHECK(k == n_intact);
  // Nothing damaged: the file is the header and whole records only.
  if ((n_intact ? ends[n_intact - 1] : header) == file.size())
    FUZZ_CHECK(!reader.next(r) && !reader.tail().torn && reader.stats().bad_regions == 0);
  return 0;
}

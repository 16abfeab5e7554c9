// The importers of other tools' files (io/kf_gins.h: the KF-GINS / OB_GINS
// IMU, GNSS and truth text files; io/rtklib_pos.h: RTKLIB .pos solutions) on
// any file. Invariants as for navd's own CSV files (csv_fuzz.cpp).
// Input: u8 reader (% 4: KF-GINS IMU, GNSS, truth; RTKLIB .pos), then the file.
#include "io/kf_gins.h"
#include "io/rtklib_pos.h"
#include "tests/fuzz/sample_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static navd::fuzz::MemoryFile file;
  navd::fuzz::Input in(data, size);
  const int which = in.u8() % 4;
  file.write(in.rest(), in.left());
  try {
    switch (which) {
      case 0: navd::fuzz::check_imu(navd::io::read_kf_gins_imu(file.path())); break;
      case 1: navd::fuzz::check_gps(navd::io::read_kf_gins_gnss(file.path())); break;
      case 2: navd::fuzz::check_table(navd::io::read_kf_gins_nav(file.path())); break;
      default: navd::fuzz::check_gps(navd::io::read_rtklib_pos(file.path())); break;
    }
  } catch (const navd::io::FormatError&) {
  }
  return 0;
}

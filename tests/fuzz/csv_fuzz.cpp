// navd's CSV readers (io/: imu.csv, gps.csv, mag.csv, truth/solution.csv,
// truth_sensors.csv) on any file. Invariants: a file that cannot be one of
// its kind is refused with a FormatError (any other exception is a crash);
// what is read has strictly increasing times and finite values within their
// domains (sample_checks.h), one sample per row read.
// Input: u8 reader (% 5), then the file.
#include "io/gps_csv.h"
#include "io/imu_csv.h"
#include "io/mag_csv.h"
#include "io/nav_csv.h"
#include "tests/fuzz/sample_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static navd::fuzz::MemoryFile file;
  navd::fuzz::Input in(data, size);
  const int which = in.u8() % 5;
  file.write(in.rest(), in.left());
  try {
    switch (which) {
      case 0: navd::fuzz::check_imu(navd::io::read_imu_csv(file.path())); break;
      case 1: navd::fuzz::check_gps(navd::io::read_gps_csv(file.path())); break;
      case 2: {
        const auto r = navd::io::read_mag_csv(file.path());
        FUZZ_CHECK(r.report.rows_read == r.data.size());
        for (std::size_t i = 0; i < r.data.size(); ++i) {
          FUZZ_CHECK(i == 0 || r.data[i].t_ns > r.data[i - 1].t_ns);
          FUZZ_CHECK(r.data[i].B_m_nT.allFinite());
        }
        break;
      }
      case 3: navd::fuzz::check_table(navd::io::read_nav_csv(file.path())); break;
      default: navd::fuzz::check_table(navd::io::read_truth_sensors_csv(file.path())); break;
    }
  } catch (const navd::io::FormatError&) {
  }
  return 0;
}

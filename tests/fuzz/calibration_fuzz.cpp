// The calibration file loader (drivers/imu/calibration_file.h) on any text.
// Invariants: a file it refuses is refused with a CalibrationFileError, and
// one it accepts is written back by write_calibration() into a file that it
// accepts again and that writes the same text (17-digit round trip).
#include <sstream>
#include <string>

#include "drivers/imu/calibration_file.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

std::string written(const navd::drv::ImuCalibration& cal) {
  std::ostringstream out;
  navd::drv::write_calibration(cal, out);
  return out.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string once;
  try {
    once = written(navd::drv::parse_calibration(text, "fuzz.cal.toml"));
  } catch (const navd::drv::CalibrationFileError&) {
    return 0;
  }
  std::string twice;
  try {
    twice = written(navd::drv::parse_calibration(once, "written.cal.toml"));
  } catch (const navd::drv::CalibrationFileError& e) {
    std::fprintf(stderr, "the written calibration is refused: %s\n", e.what());
    FUZZ_CHECK(!"write_calibration output reads back");
  }
  FUZZ_CHECK(once == twice);
  return 0;
}

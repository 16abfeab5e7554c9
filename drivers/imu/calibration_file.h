// The IMU calibration file (TOML, docs/calibration.md key by key): read
// strictly (unknown keys, wrong types and lengths are errors naming the file,
// line and key) and written back by the calibration tools and the simulator.
#pragma once

#include <cstddef>
#include <ostream>
#include <stdexcept>
#include <string>

#include "drivers/imu/calibration.h"

namespace navd::drv {

class CalibrationFileError : public std::runtime_error {
 public:
  CalibrationFileError(const std::string& file, int line, const std::string& key,
                       const std::string& why);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_, key_;
  int line_;
};

/// The largest calibration file read (a full one is about 10 KiB): a larger
/// one is refused before it is parsed, so memory stays bounded.
inline constexpr std::size_t kMaxCalibrationBytes = std::size_t{1} << 20;

/// Reads and checks a calibration file; throws CalibrationFileError (also
/// for a file above kMaxCalibrationBytes).
ImuCalibration read_calibration(const std::string& path);
/// The same from text; `name` stands for the file in messages.
ImuCalibration parse_calibration(const std::string& text, const std::string& name);

/// Writes `cal` so that parse_calibration gives it back exactly (17 digits).
void write_calibration(const ImuCalibration& cal, std::ostream& out);
/// Throws std::runtime_error naming the path when it cannot be written.
void write_calibration_file(const ImuCalibration& cal, const std::string& path);

}  // namespace navd::drv

// imu.csv (docs/formats.md): rates or increments in body axes, optional
// accelerometer temperatures.
#pragma once

#include <string>
#include <vector>

#include "core/samples.h"
#include "io/csv_writer.h"
#include "io/read_report.h"

namespace navd::io {

/// The columns of imu.csv in the order navd writes them.
std::vector<std::string> imu_columns(bool increments, bool temperature);

/// Reads imu.csv. Rates or increments are told apart by the header (and set
/// ImuSample::increments); temperatures are read when all three temp columns
/// are there. Timestamps must be strictly increasing.
ReadResult<std::vector<ImuSample>> read_imu_csv(const std::string& path);

/// Streams ImuSamples to imu.csv.
class ImuCsvWriter {
 public:
  ImuCsvWriter(std::string path, bool increments, bool temperature,
               const std::string& comment = "");
  /// Throws std::invalid_argument if the sample is not of the kind the file
  /// was opened for (rates/increments, with/without temperature).
  void write(const ImuSample& s);
  void close() { out_.close(); }

 private:
  CsvWriter out_;
  bool increments_, temperature_;
};

/// Writes all samples; the kind follows the first. Throws std::invalid_argument
/// if there are none.
void write_imu_csv(const std::string& path, const std::vector<ImuSample>& samples,
                   const std::string& comment = "");

}  // namespace navd::io

// mag.csv (docs/formats.md): magnetometer readings in its own axes (nT).
#pragma once

#include <string>
#include <vector>

#include "core/samples.h"
#include "io/csv_writer.h"
#include "io/read_report.h"

namespace navd::io {

/// The columns of mag.csv.
std::vector<std::string> mag_columns();

/// Reads mag.csv; timestamps must be strictly increasing.
ReadResult<std::vector<MagSample>> read_mag_csv(const std::string& path);

/// Streams MagSamples to mag.csv.
class MagCsvWriter {
 public:
  explicit MagCsvWriter(std::string path, const std::string& comment = "");
  void write(const MagSample& s);
  void close() { out_.close(); }

 private:
  CsvWriter out_;
};

/// Writes all samples; throws std::invalid_argument if there are none.
void write_mag_csv(const std::string& path, const std::vector<MagSample>& samples,
                   const std::string& comment = "");

}  // namespace navd::io

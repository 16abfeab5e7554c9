// gps.csv (docs/formats.md): GPS position/velocity fixes; degrees in the
// file, radians in GpsSample.
#pragma once

#include <string>
#include <vector>

#include "core/samples.h"
#include "io/csv_writer.h"
#include "io/read_report.h"

namespace navd::io {

/// The columns of gps.csv as navd writes them (the optional fix and t_rx_s
/// included).
std::vector<std::string> gps_columns();

/// Reads gps.csv. Without a fix column fix is Single; without t_rx_s the
/// arrival time is the time of validity; vn, ve, vd may be empty or nan: a
/// row without vn or ve has no velocity, one without vd only a horizontal
/// one. Timestamps must be strictly increasing.
ReadResult<std::vector<GpsSample>> read_gps_csv(const std::string& path);

/// Streams GpsSamples to gps.csv (all columns; a sample without velocity
/// leaves vn, ve, vd empty, one without a vertical velocity vd).
class GpsCsvWriter {
 public:
  explicit GpsCsvWriter(std::string path, const std::string& comment = "");
  void write(const GpsSample& s);
  void close() { out_.close(); }

 private:
  CsvWriter out_;
};

/// Writes all samples; throws std::invalid_argument if there are none.
void write_gps_csv(const std::string& path, const std::vector<GpsSample>& samples,
                   const std::string& comment = "");

}  // namespace navd::io

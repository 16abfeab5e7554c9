// Choice of input file format (navtool --format): navd's CSV files or the
// KF-GINS dataset text files (kf_gins.h).
#pragma once

#include <string>
#include <vector>

#include "core/samples.h"
#include "io/nav_table.h"
#include "io/read_report.h"

namespace navd::io {

enum class InputFormat { Csv, KfGins };

/// "csv" or "kf-gins"; throws std::invalid_argument naming the accepted values.
InputFormat parse_input_format(const std::string& name);

ReadResult<std::vector<ImuSample>> read_imu(const std::string& path, InputFormat format);
ReadResult<std::vector<GpsSample>> read_gps(const std::string& path, InputFormat format);
/// truth.csv, or the KF-GINS truth .nav file.
ReadResult<NavTable> read_truth(const std::string& path, InputFormat format);

}  // namespace navd::io

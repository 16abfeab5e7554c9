#include "io/input_format.h"

#include <stdexcept>

#include "io/gps_csv.h"
#include "io/imu_csv.h"
#include "io/kf_gins.h"
#include "io/nav_csv.h"

namespace navd::io {

InputFormat parse_input_format(const std::string& name) {
  if (name == "csv") return InputFormat::Csv;
  if (name == "kf-gins") return InputFormat::KfGins;
  throw std::invalid_argument("unknown input format '" + name + "' (expected csv or kf-gins)");
}

ReadResult<std::vector<ImuSample>> read_imu(const std::string& path, InputFormat format) {
  return format == InputFormat::Csv ? read_imu_csv(path) : read_kf_gins_imu(path);
}

ReadResult<std::vector<GpsSample>> read_gps(const std::string& path, InputFormat format) {
  return format == InputFormat::Csv ? read_gps_csv(path) : read_kf_gins_gnss(path);
}

ReadResult<NavTable> read_truth(const std::string& path, InputFormat format) {
  return format == InputFormat::Csv ? read_nav_csv(path) : read_kf_gins_nav(path);
}

}  // namespace navd::io

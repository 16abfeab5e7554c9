#include "io/gps_csv.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/units.h"
#include "io/csv_header.h"
#include "io/sample_rows.h"

namespace navd::io {
namespace {
const std::vector<std::string> kRequired = {
    "t_s",       "lat_deg",   "lon_deg",   "h_m",        "vn_mps", "ve_mps",
    "vd_mps",    "sigma_n_m", "sigma_e_m", "sigma_d_m", "sigma_v_mps"};
}  // namespace

std::vector<std::string> gps_columns() {
  auto cols = kRequired;
  cols.push_back("fix");
  cols.push_back("t_rx_s");
  return cols;
}

ReadResult<std::vector<GpsSample>> read_gps_csv(const std::string& path) {
  TextFile file(path);
  const CsvHeader header = CsvHeader::read(file);
  const auto c = header.require(kRequired);
  header.reject_unknown(gps_columns());
  const detail::GpsLayout layout{c[0],         c[1],
                                 c[2],         c[3],
                                 detail::Index3{c[4], c[5], c[6]},
                                 {c[7], c[8], c[9]},
                                 c[10],        header.find("fix"),
                                 header.find("t_rx_s")};
  return detail::read_rows<GpsSample>(file, split_csv, header.names(), layout);
}

GpsCsvWriter::GpsCsvWriter(std::string path, const std::string& comment)
    : out_(std::move(path), column_specs(gps_columns()), comment) {}

void GpsCsvWriter::write(const GpsSample& s) {
  const double none = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d v = s.has_velocity ? s.v_n_mps : Eigen::Vector3d::Constant(none);
  if (!s.has_vertical_velocity) v.z() = none;
  const double row[13] = {ns_to_s(s.t_ns),      s.lat_rad * kRadToDeg, s.lon_rad * kRadToDeg,
                          s.h_m,                v.x(),                 v.y(),
                          v.z(),                s.sigma_r_n_m.x(),     s.sigma_r_n_m.y(),
                          s.sigma_r_n_m.z(),    s.sigma_v_mps,         static_cast<double>(s.fix),
                          ns_to_s(s.t_rx_ns)};
  out_.write_row(row);
}

void write_gps_csv(const std::string& path, const std::vector<GpsSample>& samples,
                   const std::string& comment) {
  if (samples.empty()) throw std::invalid_argument(path + ": no GPS samples to write");
  GpsCsvWriter w(path, comment);
  for (const auto& s : samples) w.write(s);
  w.close();
}

}  // namespace navd::io

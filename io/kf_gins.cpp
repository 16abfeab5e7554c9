#include "io/kf_gins.h"

#include "io/sample_rows.h"

namespace navd::io {

ReadResult<std::vector<ImuSample>> read_kf_gins_imu(const std::string& path) {
  TextFile file(path);
  const detail::ImuLayout layout{0, {1, 2, 3}, {4, 5, 6}, std::nullopt, true};
  return detail::read_rows<ImuSample>(
      file, split_blanks, {"t_s", "dtheta_x", "dtheta_y", "dtheta_z", "dvel_x", "dvel_y", "dvel_z"},
      layout);
}

ReadResult<std::vector<GpsSample>> read_kf_gins_gnss(const std::string& path) {
  TextFile file(path);
  const detail::GpsLayout layout{0,           1,           2,           3, std::nullopt,
                                 {4, 5, 6},   std::nullopt, std::nullopt, std::nullopt};
  return detail::read_rows<GpsSample>(
      file, split_blanks, {"t_s", "lat_deg", "lon_deg", "h_m", "std_lat_m", "std_lon_m", "std_h_m"},
      layout);
}

ReadResult<NavTable> read_kf_gins_nav(const std::string& path) {
  TextFile file(path);
  std::vector<std::string> columns = nav_columns();
  columns.push_back("week");
  ReadResult<NavTable> out{NavTable(columns), {}};
  // Table columns t_s..yaw_deg come from fields 1..10, week from field 0.
  const std::vector<std::size_t> source = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 0};
  detail::read_table_rows(file, split_blanks,
                          {"week", "sow", "lat_deg", "lon_deg", "h_m", "vn", "ve", "vd",
                           "roll_deg", "pitch_deg", "yaw_deg"},
                          1, source, out);
  return out;
}

}  // namespace navd::io

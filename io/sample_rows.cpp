#include "io/sample_rows.h"

#include <cmath>

#include "core/units.h"

namespace navd::io::detail {
namespace {

bool vec3(RowParser& row, const Index3& idx, Eigen::Vector3d& v) {
  return row.number(idx[0], v.x()) && row.number(idx[1], v.y()) && row.number(idx[2], v.z());
}

bool positive(RowParser& row, std::size_t i, double v) {
  return v > 0.0 || row.reject(i, SkipReason::BadValue, "sigma must be positive");
}
}  // namespace

bool parse_row(RowParser& row, const ImuLayout& l, ImuSample& s) {
  s.increments = l.increments;
  if (!row.time_ns(l.t, s.t_ns) || !vec3(row, l.w, s.w_ib_b_radps) || !vec3(row, l.f, s.f_b_mps2)) {
    return false;
  }
  s.has_temperature = l.temp.has_value();
  return !l.temp || vec3(row, *l.temp, s.temp_a_C);
}

bool parse_row(RowParser& row, const GpsLayout& l, GpsSample& s) {
  double lat_deg, lon_deg;
  if (!row.time_ns(l.t, s.t_ns) || !row.number(l.lat_deg, lat_deg) ||
      !row.number(l.lon_deg, lon_deg) || !row.number(l.h, s.h_m)) {
    return false;
  }
  if (std::abs(lat_deg) > 90.0) return row.reject(l.lat_deg, SkipReason::BadValue, "not in [-90, 90]");
  if (std::abs(lon_deg) > 180.0) {
    return row.reject(l.lon_deg, SkipReason::BadValue, "not in [-180, 180]");
  }
  s.lat_rad = lat_deg * kDegToRad;
  s.lon_rad = lon_deg * kDegToRad;
  if (!vec3(row, l.sigma_r, s.sigma_r_n_m)) return false;
  for (int k = 0; k < 3; ++k) {
    if (!positive(row, l.sigma_r[k], s.sigma_r_n_m[k])) return false;
  }
  s.has_velocity = false;
  s.v_n_mps.setZero();
  if (l.v) {
    const Index3& v = *l.v;
    Eigen::Vector3d vel;
    if (!row.number_or_empty(v[0], vel.x()) || !row.number_or_empty(v[1], vel.y()) ||
        !row.number_or_empty(v[2], vel.z())) {
      return false;
    }
    // What the row carries is used: a horizontal velocity without vd (a
    // receiver giving speed and course) is fused as horizontal only. A vd
    // without vn and ve has no place in GpsSample and is dropped.
    s.has_velocity = !std::isnan(vel.x()) && !std::isnan(vel.y());
    s.has_vertical_velocity = s.has_velocity && !std::isnan(vel.z());
    if (s.has_velocity) s.v_n_mps << vel.x(), vel.y(), s.has_vertical_velocity ? vel.z() : 0.0;
  }
  if (l.sigma_v) {
    double sv;
    if (!row.number_or_empty(*l.sigma_v, sv)) return false;
    if (s.has_velocity && std::isnan(sv)) {
      return row.reject(*l.sigma_v, SkipReason::NotANumber, "empty, but the row has a velocity");
    }
    if (!std::isnan(sv)) {
      if (!positive(row, *l.sigma_v, sv)) return false;
      s.sigma_v_mps = sv;
    }
  }
  s.fix = GpsFix::Single;
  if (l.fix) {
    double f;
    if (!row.number(*l.fix, f)) return false;
    if (f != 0.0 && f != 1.0 && f != 2.0 && f != 4.0 && f != 5.0) {
      return row.reject(*l.fix, SkipReason::BadValue, "fix code must be 0, 1, 2, 4 or 5");
    }
    s.fix = static_cast<GpsFix>(static_cast<int>(f));
  }
  s.t_rx_ns = s.t_ns;
  if (l.t_rx) {
    if (!row.instant_ns(*l.t_rx, s.t_rx_ns)) return false;
    if (s.t_rx_ns < s.t_ns) {
      return row.reject(*l.t_rx, SkipReason::BadValue, "arrival before the time of validity");
    }
  }
  return true;
}

bool parse_row(RowParser& row, const MagLayout& l, MagSample& s) {
  return row.time_ns(l.t, s.t_ns) && vec3(row, l.B, s.B_m_nT);
}

void read_table_rows(TextFile& file, Splitter split, std::vector<std::string> names,
                     std::size_t time_field, const std::vector<std::size_t>& source,
                     ReadResult<NavTable>& out) {
  out.data.reserve(file.rows_left(names.size()));
  RowParser row(out.report, file, std::move(names));
  std::vector<std::string_view> fields;
  std::vector<double> values(source.size());
  std::string_view line;
  while (file.next(line)) {
    split(line, fields);
    if (!row.begin(fields)) continue;
    bool ok = true;
    for (std::size_t k = 0; ok && k < source.size(); ++k) {
      ok = source[k] == time_field ? row.time_s(source[k], values[k])
                                   : row.number(source[k], values[k]);
    }
    if (!ok) continue;
    row.accept();
    out.data.add_row(values.data());
  }
  if (out.report.rows_read == 0 && out.report.clean()) {
    throw FormatError(file.path(), 0, "", "no data rows");
  }
}

}  // namespace navd::io::detail

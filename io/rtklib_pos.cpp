#include "io/rtklib_pos.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "core/units.h"
#include "io/row_parser.h"
#include "io/text_file.h"

namespace navd::io {
namespace {

// GPS - UTC since 2017-01-01; a UTC solution file is taken to be later.
constexpr int kLeapSeconds = 18;
constexpr std::int64_t kDay_s = 86400;
// Days from 1970-01-01 to 1980-01-06.
constexpr std::int64_t kGpsEpochDays = 3657;

// Howard Hinnant's days_from_civil: days since 1970-01-01 of a Gregorian date.
std::int64_t days_from_civil(int y, int m, int d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

// The columns this reader uses, as RTKLIB names them in the header.
enum Col { Lat, Lon, H, Q, Sdn, Sde, Sdu, Sdne, Sdeu, Sdun, Vn, Ve, Vu, Sdvn, Sdve, Sdvu, Sdvne, Sdveu, Sdvun, kCols };
const char* const kNames[kCols] = {"latitude(deg)", "longitude(deg)", "height(m)", "Q", "sdn(m)", "sde(m)",
                                   "sdu(m)", "sdne(m)", "sdeu(m)", "sdun(m)", "vn(m/s)", "ve(m/s)",
                                   "vu(m/s)", "sdvn", "sdve", "sdvu", "sdvne", "sdveu", "sdvun"};
// Position in a data row of each column (2 time fields first) in RTKLIB's
// default layout, used when the file has no column header.
const int kDefault[kCols] = {2, 3, 4, 5, 7, 8, 9, 10, 11, 12, 15, 16, 17, 18, 19, 20, 21, 22, 23};

struct Layout {
  std::optional<std::size_t> at[kCols];
  std::size_t fields = 24;
  bool utc = false;
};

Layout from_header(const std::string& path, std::size_t line_no, std::string_view h, Layout l) {
  std::vector<std::string_view> names;
  split_blanks(h.substr(1), names);  // past the '%'
  if (names.empty()) return l;
  for (auto& a : l.at) a.reset();
  const std::string_view time = names.front();
  if (time != "GPST" && time != "UTC")
    throw FormatError(path, line_no, std::string(time), "times in GPST or UTC only (RTKLIB out-timesys)");
  l.utc = time == "UTC";
  for (std::size_t i = 1; i < names.size(); ++i) {
    if (names[i] == "x-ecef(m)" || names[i] == "e-baseline(m)" || names[i].rfind("latitude(d'", 0) == 0)
      throw FormatError(path, line_no, std::string(names[i]),
                        "latitude/longitude/height in degrees only (RTKLIB out-solformat=llh, out-degform=deg)");
    for (int c = 0; c < kCols; ++c)
      if (names[i] == kNames[c]) l.at[c] = i + 1;  // the time takes two fields, its name one
  }
  for (int c : {Lat, Lon, H, Q, Sdn, Sde, Sdu})
    if (!l.at[c]) throw FormatError(path, line_no, kNames[c], "missing from the column header");
  l.fields = names.size() + 1;
  return l;
}

bool is_column_header(std::string_view line) {
  std::vector<std::string_view> f;
  split_blanks(line.substr(1), f);
  return !f.empty() && (f.front() == "GPST" || f.front() == "UTC" || f.front() == "JST" ||
                        f.front() == "GPST/UTC");
}

// The two time fields as GPS ns: calendar or week and seconds.
bool row_time(RowParser& row, const std::vector<std::string_view>& f, bool utc, std::int64_t& t_ns) {
  int y, mo, d, hh, mi;
  double sec;
  const std::string date(f[0]), clock(f[1]);
  if (std::sscanf(date.c_str(), "%d/%d/%d", &y, &mo, &d) == 3) {
    if (std::sscanf(clock.c_str(), "%d:%d:%lf", &hh, &mi, &sec) != 3)
      return row.reject(1, SkipReason::NotANumber, "'" + clock + "' is not hh:mm:ss.sss");
    // Out of range, the fields are damage, and GPS ns of years past 2262
    // would overflow (found by fuzzing).
    if (y < 1980 || y > 2200 || mo < 1 || mo > 12 || d < 1 || d > 31)
      return row.reject(0, SkipReason::BadValue, "'" + date + "' is not a date from 1980 to 2200");
    if (hh < 0 || hh > 23 || mi < 0 || mi > 59 || !(sec >= 0.0 && sec < 61.0))
      return row.reject(1, SkipReason::BadValue, "'" + clock + "' is not a time of day");
    t_ns = gpst_calendar_to_gps_ns(y, mo, d, hh, mi, sec);
  } else {
    double week, tow;
    if (!row.number(0, week) || !row.number(1, tow)) return false;
    if (!(week >= 0.0 && week <= 11000.0))
      return row.reject(0, SkipReason::BadValue, "GPS week " + std::string(f[0]) + " is outside 0 to 11000");
    if (!(tow >= 0.0 && tow < 7 * kDay_s))
      return row.reject(1, SkipReason::BadValue, "time of week " + std::string(f[1]) + " is outside a week");
    t_ns = static_cast<std::int64_t>(week) * 7 * kDay_s * 1'000'000'000 + s_to_ns(tow);
  }
  if (utc) t_ns += static_cast<std::int64_t>(kLeapSeconds) * 1'000'000'000;
  return true;
}

// Per-axis sigmas bounding the 3 x 3 covariance given by RTKLIB's signed
// square roots (diagonal sd, off-diagonal ne, eu, un).
Eigen::Vector3d bounding_sigma(const double sd[3], double ne, double eu, double un) {
  const auto c = [](double s) { return s * std::abs(s); };
  const double sum[3] = {c(sd[0]) + std::abs(c(ne)) + std::abs(c(un)),
                         c(sd[1]) + std::abs(c(ne)) + std::abs(c(eu)),
                         c(sd[2]) + std::abs(c(eu)) + std::abs(c(un))};
  return {std::sqrt(sum[0]), std::sqrt(sum[1]), std::sqrt(sum[2])};
}

std::optional<GpsFix> fix_of(double q) {
  if (!(q >= 1.0 && q <= 6.0)) return std::nullopt;  // and before the cast: 1e97 is no int
  switch (static_cast<int>(q)) {
    case 1: return GpsFix::RtkFixed;
    case 2: return GpsFix::RtkFloat;
    case 3: case 4: case 6: return GpsFix::Differential;
    case 5: return GpsFix::Single;
    default: return std::nullopt;
  }
}

}  // namespace

std::int64_t gpst_calendar_to_gps_ns(int year, int month, int day, int hour, int minute, double second) {
  const std::int64_t days = days_from_civil(year, month, day) - kGpsEpochDays;
  return (days * kDay_s + hour * 3600 + minute * 60) * 1'000'000'000 + s_to_ns(second);
}

ReadResult<std::vector<GpsSample>> read_rtklib_pos(const std::string& path) {
  TextFile file(path);
  ReadResult<std::vector<GpsSample>> out;
  Layout l;
  for (int c = 0; c < kCols; ++c) l.at[c] = static_cast<std::size_t>(kDefault[c]);
  std::vector<std::string> names;
  auto name_fields = [&] {
    names.assign(l.fields, "-");
    names[0] = "date";
    names[1] = "time";
    for (int c = 0; c < kCols; ++c)
      if (l.at[c] && *l.at[c] < l.fields) names[*l.at[c]] = kNames[c];
  };
  name_fields();
  std::optional<RowParser> row;
  row.emplace(out.report, file, names);
  std::vector<std::string_view> f;
  std::string_view line;
  std::int64_t last_t = INT64_MIN;
  out.data.reserve(file.rows_left(names.size()));
  while (file.next(line)) {
    if (line.front() == '%') {
      if (is_column_header(line)) {
        l = from_header(path, file.line_no(), line, l);
        name_fields();
        row.emplace(out.report, file, names);
      }
      continue;
    }
    split_blanks(line, f);
    if (!row->begin(f)) continue;
    GpsSample s;
    double v[kCols];
    bool ok = row_time(*row, f, l.utc, s.t_ns);
    for (int c = 0; ok && c < kCols; ++c) {
      v[c] = std::nan("");
      if (l.at[c] && *l.at[c] < f.size()) ok = row->number_or_empty(*l.at[c], v[c]);
    }
    if (!ok) continue;
    for (int c : {Lat, Lon, H, Q, Sdn, Sde, Sdu})
      if (std::isnan(v[c])) {
        row->reject(*l.at[c], SkipReason::NotFinite, "required");
        ok = false;
        break;
      }
    if (!ok) continue;
    if (s.t_ns <= last_t) {
      row->reject(1, SkipReason::TimeOrder, "does not increase on the previous row's time");
      continue;
    }
    if (std::abs(v[Lat]) > 90.0 || std::abs(v[Lon]) > 180.0) {
      row->reject(*l.at[Lat], SkipReason::BadValue, "latitude or longitude out of range");
      continue;
    }
    const std::optional<GpsFix> fix = fix_of(v[Q]);
    if (!fix || v[Q] != std::floor(v[Q])) {
      row->reject(*l.at[Q], SkipReason::BadValue, "Q must be 1 to 6");
      continue;
    }
    if (!(v[Sdn] > 0.0 && v[Sde] > 0.0 && v[Sdu] > 0.0)) {
      row->reject(*l.at[Sdn], SkipReason::BadValue, "sigmas must be positive");
      continue;
    }
    const auto zero_nan = [](double x) { return std::isnan(x) ? 0.0 : x; };
    s.lat_rad = v[Lat] * kDegToRad;
    s.lon_rad = v[Lon] * kDegToRad;
    s.h_m = v[H];
    s.fix = *fix;
    const double sd[3] = {v[Sdn], v[Sde], v[Sdu]};
    s.sigma_r_n_m = bounding_sigma(sd, zero_nan(v[Sdne]), zero_nan(v[Sdeu]), zero_nan(v[Sdun]));
    // Up turned to down changes the sign of the up correlations only, which
    // enter the bounding sigmas through their absolute values.
    s.has_velocity = !std::isnan(v[Vn]) && !std::isnan(v[Ve]) && !std::isnan(v[Sdvn]) &&
                     !std::isnan(v[Sdve]) && v[Sdvn] > 0.0 && v[Sdve] > 0.0;
    s.has_vertical_velocity = s.has_velocity && !std::isnan(v[Vu]) && !std::isnan(v[Sdvu]) && v[Sdvu] > 0.0;
    if (s.has_velocity) {
      s.v_n_mps << v[Vn], v[Ve], s.has_vertical_velocity ? -v[Vu] : 0.0;
      const double sdv[3] = {v[Sdvn], v[Sdve], s.has_vertical_velocity ? v[Sdvu] : 0.0};
      const Eigen::Vector3d bv = bounding_sigma(sdv, zero_nan(v[Sdvne]), zero_nan(v[Sdveu]),
                                                s.has_vertical_velocity ? zero_nan(v[Sdvun]) : 0.0);
      s.sigma_v_mps = s.has_vertical_velocity ? bv.maxCoeff() : bv.head<2>().maxCoeff();
    } else {
      s.v_n_mps.setZero();
    }
    // Squares of sigmas or covariances near 1e154 overflow (found by fuzzing).
    if (!s.sigma_r_n_m.allFinite() || !std::isfinite(s.sigma_v_mps)) {
      row->reject(*l.at[Sdn], SkipReason::BadValue, "a sigma or covariance is too large");
      continue;
    }
    s.t_rx_ns = s.t_ns;
    row->accept();
    last_t = s.t_ns;
    out.data.push_back(s);
  }
  if (out.data.empty() && out.report.clean()) throw FormatError(path, 0, "", "no solution rows");
  return out;
}

}  // namespace navd::io

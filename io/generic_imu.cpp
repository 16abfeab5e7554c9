#include "io/generic_imu.h"

#include <map>
#include <stdexcept>

#include "core/units.h"
#include "io/row_parser.h"
#include "io/text_file.h"

namespace navd::io {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t p = s.find(sep, start);
    out.push_back(trim(s.substr(start, p - start)));
    if (p == std::string::npos) return out;
    start = p + 1;
  }
}

[[noreturn]] void bad(const std::string& key, const std::string& why) {
  throw std::invalid_argument("--imu-map: " + key + ": " + why);
}

double number(const std::string& key, const std::string& v) {
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty()) bad(key, "'" + v + "' is not a number");
  return x;
}

void columns(GenericImuMap& m, const std::string& v) {
  const std::vector<std::string> names = split(v, ',');
  const char* rate[6] = {"ax", "ay", "az", "gx", "gy", "gz"};
  const char* inc[6] = {"dvx", "dvy", "dvz", "dthx", "dthy", "dthz"};
  int found_rate = 0, found_inc = 0, found_time = 0;
  std::map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "-") continue;
    if (!at.emplace(names[i], i).second) bad("columns", "'" + names[i] + "' named twice");
  }
  for (const auto& [name, i] : at) {
    bool known = name == "t" || name == "tick";
    found_time += known;
    for (int k = 0; k < 6; ++k) {
      found_rate += name == rate[k];
      found_inc += name == inc[k];
      known |= name == rate[k] || name == inc[k];
    }
    if (!known)
      bad("columns", "unknown name '" + name +
                         "' (t, tick, ax ay az gx gy gz, dvx dvy dvz dthx dthy dthz, or - to ignore)");
  }
  if (found_time != 1) bad("columns", "exactly one of t (seconds) and tick must be named");
  if (!((found_rate == 6 && found_inc == 0) || (found_inc == 6 && found_rate == 0)))
    bad("columns", "all six of ax ay az gx gy gz (rates) or of dvx dvy dvz dthx dthy dthz (increments)");
  m.increments = found_inc == 6;
  const char** n = m.increments ? inc : rate;
  for (int k = 0; k < 3; ++k) {
    m.accel[k] = at.at(n[k]);
    m.gyro[k] = at.at(n[3 + k]);
  }
  m.tick = at.count("tick") > 0;
  m.time = m.tick ? at.at("tick") : at.at("t");
  m.fields = names.size();
}

Eigen::Matrix3d axes(const std::string& v) {
  const std::vector<std::string> a = split(v, ',');
  if (a.size() != 3) bad("axes", "three signed sensor axes for body x, y, z, e.g. x,-y,-z");
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 3; ++k) {
    std::string s = a[k];
    double sign = 1.0;
    if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
      sign = s[0] == '-' ? -1.0 : 1.0;
      s = s.substr(1);
    }
    if (s != "x" && s != "y" && s != "z") bad("axes", "'" + a[k] + "' is not a signed axis (x, -y, ...)");
    C(k, s[0] - 'x') = sign;
  }
  if (std::abs(C.determinant() - 1.0) > 1e-12)
    bad("axes", "'" + v + "' is not a rotation (each axis once, right-handed)");
  return C;
}

}  // namespace

GenericImuMap parse_generic_imu_map(const std::string& spec) {
  GenericImuMap m;
  std::string accel, gyro;  // empty: SI
  bool have_columns = false;
  for (const std::string& kv : split(spec, ';')) {
    if (kv.empty()) continue;
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos) bad(kv, "expected key=value");
    const std::string key = trim(kv.substr(0, eq)), v = trim(kv.substr(eq + 1));
    if (key == "columns") {
      columns(m, v);
      have_columns = true;
    } else if (key == "accel") {
      accel = v;
    } else if (key == "gyro") {
      gyro = v;
    } else if (key == "axes") {
      m.C_b_s = axes(v);
    } else if (key == "delimiter") {
      if (v != "comma" && v != "space") bad(key, "comma or space");
      m.blanks = v == "space";
    } else if (key == "header") {
      const double n = number(key, v);
      if (n < 0 || n != static_cast<double>(static_cast<std::size_t>(n))) bad(key, "a line count");
      m.header_lines = static_cast<std::size_t>(n);
    } else if (key == "tick_s") {
      m.tick_s = number(key, v);
      if (!(m.tick_s > 0.0)) bad(key, "must be positive");
    } else if (key == "tag") {
      m.tag_path = v;
    } else {
      bad(key, "unknown key (columns, accel, gyro, axes, delimiter, header, tick_s, tag)");
    }
  }
  if (!have_columns) bad("columns", "required");
  const std::string si = m.increments ? "m/s" : "m/s^2";
  if (accel.empty()) accel = si;
  if (accel == "g") m.accel_factor = kG0_mps2;
  else if (accel == si) m.accel_factor = 1.0;
  else bad("accel", m.increments ? "g (as g s) or m/s" : "g or m/s^2");
  const std::string deg = m.increments ? "deg" : "deg/s", rad = m.increments ? "rad" : "rad/s";
  if (gyro.empty()) gyro = rad;
  if (gyro == deg) m.gyro_factor = kDegToRad;
  else if (gyro == rad) m.gyro_factor = 1.0;
  else bad("gyro", deg + " or " + rad);
  if (!m.tag_path.empty() && !m.tick) bad("tag", "a time-tag file maps a tick column: name one in columns");
  return m;
}

GenericImuResult read_generic_imu(const std::string& path, const GenericImuMap& m) {
  GenericImuResult out;
  auto& r = out.samples;
  TextFile file(path);
  std::vector<std::string> names(m.fields, "-");
  names[m.time] = m.tick ? "tick" : "t";
  for (int k = 0; k < 3; ++k) {
    names[m.accel[k]] = std::string(m.increments ? "dv" : "a") + char('x' + k);
    names[m.gyro[k]] = std::string(m.increments ? "dth" : "g") + char('x' + k);
  }
  RowParser row(r.report, file, names);
  r.data.reserve(file.rows_left(names.size()));
  std::vector<double> ticks;
  std::vector<std::uint64_t> ends;
  std::vector<std::string_view> fields;
  std::string_view line;
  double last_tick = 0.0;
  bool have_tick = false;
  while (file.next(line)) {
    if (file.line_no() <= m.header_lines) continue;
    (m.blanks ? split_blanks : split_csv)(line, fields);
    if (!row.begin(fields)) continue;
    ImuSample s;
    s.increments = m.increments;
    Eigen::Vector3d a, g;
    bool ok = true;
    for (int k = 0; ok && k < 3; ++k) ok = row.number(m.accel[k], a[k]) && row.number(m.gyro[k], g[k]);
    if (!ok) continue;
    double tick = 0.0;
    if (m.tick) {
      if (!row.number(m.time, tick)) continue;
      if (have_tick && !(tick > last_tick)) {
        row.reject(m.time, SkipReason::TimeOrder, "tick does not increase on the previous row's");
        continue;
      }
      s.t_ns = s_to_ns(tick * m.tick_s);
    } else if (!row.time_ns(m.time, s.t_ns)) {
      continue;
    }
    row.accept();
    last_tick = tick;
    have_tick = true;
    s.f_b_mps2 = m.C_b_s * (m.accel_factor * a);
    s.w_ib_b_radps = m.C_b_s * (m.gyro_factor * g);
    r.data.push_back(s);
    ticks.push_back(tick);
    ends.push_back(file.end_offset());
  }
  if (r.data.empty() && r.report.clean()) throw FormatError(path, 0, "", "no data rows");
  if (!m.tag_path.empty() && !r.data.empty()) {
    const std::string tag = m.tag_path.front() == '/' || path.find('/') == std::string::npos
                                ? m.tag_path
                                : path.substr(0, path.rfind('/') + 1) + m.tag_path;
    const TimeTagFile tags = read_time_tag(tag);
    std::vector<std::int64_t> arrival(ends.size());
    for (std::size_t i = 0; i < ends.size(); ++i) arrival[i] = tags.arrival_gps_ns(ends[i]);
    out.clock = fit_tick_clock(ticks, arrival);
    for (std::size_t i = 0; i < r.data.size(); ++i) r.data[i].t_ns = out.clock->to_gps_ns(ticks[i]);
  }
  return out;
}

}  // namespace navd::io

// Reading: every table is walked by a Table that marks the keys it takes, so
// that what is left over is reported as unknown, with its line.
#include "drivers/imu/calibration_file.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <toml++/toml.h>
#include <vector>

#include "drivers/bounded_read.h"

namespace navd::drv {
namespace {

constexpr int kFormat = 1;
constexpr const char* kAxes[3] = {"x", "y", "z"};

std::string type_name(const toml::node& n) {
  std::ostringstream s;
  s << n.type();
  return s.str();
}

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

class Table {
 public:
  Table(const toml::table& t, std::string path, const std::string& file)
      : t_(t), path_(std::move(path)), file_(file) {}

  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  [[noreturn]] void fail(const toml::node* n, const std::string& k, const std::string& why) const {
    const int line = n ? line_of(*n) : line_of(t_);
    throw CalibrationFileError(file_, line > 0 ? line : 1, key(k), why);
  }

  const toml::node* take(const std::string& k) {
    const toml::node* n = t_.get(k);
    if (n) used_.push_back(k);
    return n;
  }
  const toml::node& need(const std::string& k) {
    const toml::node* n = take(k);
    if (!n) fail(nullptr, k, "missing (required)");
    return *n;
  }

  Table sub(const std::string& k, const toml::node& n) {
    if (!n.is_table()) fail(&n, k, "must be a table [" + key(k) + "], got " + type_name(n));
    return Table(*n.as_table(), key(k), file_);
  }

  double number(const toml::node& n, const std::string& k) const {
    if (const auto* d = n.as_floating_point()) return d->get();
    if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
    fail(&n, k, "expected a number, got " + type_name(n));
  }

  std::vector<double> numbers(const toml::node& n, const std::string& k, std::size_t min,
                              std::size_t max) const {
    const toml::array* a = n.as_array();
    if (!a) fail(&n, k, "expected an array of numbers, got " + type_name(n));
    if (a->size() < min || a->size() > max)
      fail(&n, k, "expected " + (min == max ? std::to_string(min)
                                            : std::to_string(min) + " to " + std::to_string(max)) +
                      " numbers, got " + std::to_string(a->size()));
    std::vector<double> v;
    for (const toml::node& e : *a) v.push_back(number(e, k));
    return v;
  }

  std::vector<std::vector<double>> rows(const toml::node& n, const std::string& k,
                                        std::size_t nrows, std::size_t min, std::size_t max) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != nrows)
      fail(&n, k, "expected " + std::to_string(nrows) + " rows (arrays of numbers)");
    std::vector<std::vector<double>> r;
    for (const toml::node& row : *a) {
      r.push_back(numbers(row, k, min, max));
      if (r.back().size() != r.front().size()) fail(&row, k, "rows of different lengths");
    }
    return r;
  }

  std::string text(const toml::node& n, const std::string& k) const {
    if (const auto* s = n.as_string()) return s->get();
    if (const auto* d = n.as_date()) {
      std::ostringstream o;
      o << *d;
      return o.str();
    }
    fail(&n, k, "expected a string, got " + type_name(n));
  }

  /// Unknown keys left over are errors.
  void done() const {
    for (auto&& [k, n] : t_) {
      const std::string name(k.str());
      bool known = false;
      for (const std::string& u : used_) known = known || u == name;
      if (!known) {
        const int line = static_cast<int>(k.source().begin.line);
        throw CalibrationFileError(file_, line > 0 ? line : line_of(n), key(name),
                                   n.is_table() ? "unknown section" : "unknown key");
      }
    }
  }

 private:
  const toml::table& t_;
  std::string path_;
  const std::string& file_;
  std::vector<std::string> used_;
};

AxisFit read_fit(Table& t, std::size_t n) {
  AxisFit f;
  f.c = t.numbers(t.need("coeff"), "coeff", n, n);
  const toml::node* cov = t.take("covariance");
  const toml::node* sig = t.take("sigma");
  if (cov && sig) t.fail(sig, "sigma", "give covariance or sigma, not both");
  if (!cov && !sig) t.fail(nullptr, "covariance", "missing: the coefficients' covariance "
                                                    "(or their sigma) is required");
  f.covariance = Eigen::MatrixXd::Zero(n, n);
  if (sig) {
    const std::vector<double> s = t.numbers(*sig, "sigma", n, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!(s[i] >= 0)) t.fail(sig, "sigma", "sigmas must be >= 0");
      f.covariance(i, i) = s[i] * s[i];
    }
  } else {
    const auto r = t.rows(*cov, "covariance", n, n, n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) f.covariance(i, j) = r[i][j];
    for (std::size_t i = 0; i < n; ++i) {
      if (!(f.covariance(i, i) >= 0)) t.fail(cov, "covariance", "negative diagonal element");
      for (std::size_t j = 0; j < i; ++j)
        if (std::abs(f.covariance(i, j) - f.covariance(j, i)) >
            1e-12 * (std::abs(f.covariance(i, j)) + std::abs(f.covariance(j, i))))
          t.fail(cov, "covariance", "not symmetric at row " + std::to_string(i) + ", column " +
                                        std::to_string(j));
    }
  }
  t.done();
  return f;
}

// [SECTION.accel.x] ... [SECTION.gyro.z]
void read_model(Table& root, const char* name, const toml::node& n, std::size_t n_accel,
                std::size_t n_gyro, std::array<AxisFit, 3>& accel, std::array<AxisFit, 3>& gyro) {
  Table model = root.sub(name, n);
  const struct {
    const char* sensor;
    std::size_t n;
    std::array<AxisFit, 3>& out;
  } sensors[] = {{"accel", n_accel, accel}, {"gyro", n_gyro, gyro}};
  // A calibration is made one procedure at a time (tilt table, then turn
  // table): either sensor may be absent, not both.
  bool any = false;
  for (const auto& s : sensors) {
    const toml::node* n_sensor = model.take(s.sensor);
    if (!n_sensor) continue;
    any = true;
    Table sensor = model.sub(s.sensor, *n_sensor);
    for (int i = 0; i < 3; ++i) {
      Table axis = sensor.sub(kAxes[i], sensor.need(kAxes[i]));
      s.out[i] = read_fit(axis, s.n);
    }
    sensor.done();
  }
  if (!any) model.fail(nullptr, "accel", "missing: give [" + model.key("accel") + "] or [" +
                                             model.key("gyro") + "] (or both)");
  model.done();
}

void read_temperature(Table& t, const char* sensor, bool& has, std::array<TemperatureScale, 3>& s) {
  const std::string off = std::string(sensor) + "_offset_C";
  const std::string scale = std::string(sensor) + "_scale_C_per_V";
  const toml::node* o = t.take(off);
  const toml::node* k = t.take(scale);
  if (!o && !k) return;
  if (!o || !k) t.fail(o ? o : k, o ? scale : off, "missing: give both " + off + " and " + scale);
  const std::vector<double> ov = t.numbers(*o, off, 3, 3), kv = t.numbers(*k, scale, 3, 3);
  for (int i = 0; i < 3; ++i) {
    if (kv[i] == 0.0) t.fail(k, scale, "a scale of 0 cannot be inverted");
    s[i] = {ov[i], kv[i]};
  }
  has = true;
}

void read_thermal_rows(Table& t, const char* k, ThermalModel& m) {
  const toml::node* n = t.take(k);
  if (!n) return;
  const auto r = t.rows(*n, k, 3, 1, ThermalModel::kMaxOrder);
  m.order = static_cast<int>(r[0].size());
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < m.order; ++j) m.c(i, j) = r[i][j];
}

ImuCalibration read_root(const toml::table& doc, const std::string& file) {
  ImuCalibration cal;
  Table root(doc, "", file);
  const toml::node& fmt = root.need("format");
  if (!fmt.is_integer() || fmt.as_integer()->get() != kFormat)
    root.fail(&fmt, "format", "expected the integer " + std::to_string(kFormat));
  const toml::node& serial = root.need("serial");
  if (!serial.is_integer() || serial.as_integer()->get() < 0 ||
      serial.as_integer()->get() > 0xFFFFFFFFll)
    root.fail(&serial, "serial", "expected the device's serial number, an integer 0..4294967295");
  cal.serial = static_cast<std::uint32_t>(serial.as_integer()->get());
  if (const toml::node* n = root.take("device_model")) cal.device_model = root.text(*n, "device_model");
  if (const toml::node* n = root.take("date")) cal.date = root.text(*n, "date");
  if (const toml::node* n = root.take("paper")) {
    read_model(root, "paper", *n, kAccelTerms.size(), kGyroTerms.size(), cal.accel, cal.gyro);
    cal.has_paper = true;
  }
  if (const toml::node* n = root.take("manufacturer")) {
    read_model(root, "manufacturer", *n, kManufacturerTerms.size(), kManufacturerTerms.size(),
               cal.accel_mfr, cal.gyro_mfr);
    cal.has_manufacturer = true;
  }
  if (!cal.has_paper && !cal.has_manufacturer)
    root.fail(nullptr, "paper", "missing: a [paper] or [manufacturer] model is required");
  if (const toml::node* n = root.take("charge_injection")) {
    Table ci = root.sub("charge_injection", *n);
    const std::vector<double> k = ci.numbers(ci.need("kappa"), "kappa", 16, 16);
    for (int i = 0; i < adc::kChannels; ++i) cal.kappa[i] = k[i];
    ci.done();
  }
  if (const toml::node* n = root.take("temperature")) {
    Table t = root.sub("temperature", *n);
    read_temperature(t, "accel", cal.has_accel_temp, cal.accel_temp);
    read_temperature(t, "gyro", cal.has_gyro_temp, cal.gyro_temp);
    t.done();
  }
  if (const toml::node* n = root.take("thermal")) {
    Table t = root.sub("thermal", *n);
    if (const toml::node* r = t.take("reference_C"))
      cal.accel_thermal.T_ref_C = cal.gyro_thermal.T_ref_C = t.number(*r, "reference_C");
    read_thermal_rows(t, "accel_coeff_mps2", cal.accel_thermal);
    read_thermal_rows(t, "gyro_coeff_radps", cal.gyro_thermal);
    t.done();
  }
  root.done();
  return cal;
}

// ---- writing

std::string quoted(const std::string& s) {
  std::ostringstream o;
  o << '"';
  for (const unsigned char ch : s) {
    if (ch == '"' || ch == '\\') o << '\\' << ch;
    else if (ch < 0x20 || ch == 0x7F)
      o << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(ch)
        << std::dec;
    else o << ch;
  }
  o << '"';
  return o.str();
}

template <class It>
void write_list(std::ostream& out, It begin, It end) {
  out << '[';
  for (It i = begin; i != end; ++i) out << (i == begin ? "" : ", ") << *i;
  out << ']';
}

std::string term_names(const int* terms, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += (i ? " C" : "C") + std::to_string(terms[i]);
  return s;
}

void write_model(std::ostream& out, const char* name, const std::array<AxisFit, 3>& accel,
                 const std::array<AxisFit, 3>& gyro, const std::string& accel_terms,
                 const std::string& gyro_terms) {
  const struct {
    const char* sensor;
    const std::array<AxisFit, 3>& fits;
    const std::string& terms;
  } sensors[] = {{"accel", accel, accel_terms}, {"gyro", gyro, gyro_terms}};
  for (const auto& s : sensors)
    for (int i = 0; i < 3 && !s.fits[0].c.empty(); ++i) {
      const AxisFit& f = s.fits[i];
      out << "\n[" << name << '.' << s.sensor << '.' << kAxes[i] << "]\n# " << s.terms << '\n'
          << "coeff = ";
      write_list(out, f.c.begin(), f.c.end());
      out << "\ncovariance = [\n";
      for (Eigen::Index r = 0; r < f.covariance.rows(); ++r) {
        out << "  ";
        const Eigen::VectorXd row = f.covariance.row(r).transpose();
        write_list(out, row.data(), row.data() + row.size());
        out << ",\n";
      }
      out << "]\n";
    }
}

void write_thermal_rows(std::ostream& out, const char* key, const ThermalModel& m) {
  if (m.order == 0) return;
  out << key << " = [";
  for (int i = 0; i < 3; ++i) {
    out << (i ? ", " : "");
    const Eigen::VectorXd row = m.c.row(i).head(m.order).transpose();
    write_list(out, row.data(), row.data() + row.size());
  }
  out << "]\n";
}

void write_temperature(std::ostream& out, const char* sensor,
                       const std::array<TemperatureScale, 3>& s) {
  out << sensor << "_offset_C = [" << s[0].offset_C << ", " << s[1].offset_C << ", "
      << s[2].offset_C << "]\n"
      << sensor << "_scale_C_per_V = [" << s[0].scale_C_per_V << ", " << s[1].scale_C_per_V
      << ", " << s[2].scale_C_per_V << "]\n";
}

}  // namespace

CalibrationFileError::CalibrationFileError(const std::string& file, int line,
                                           const std::string& key, const std::string& why)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? "" : "key '" + key + "': ") + why),
      file_(file), key_(key), line_(line) {}

ImuCalibration parse_calibration(const std::string& text, const std::string& name) {
  toml::table doc;
  try {
    doc = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw CalibrationFileError(name, static_cast<int>(e.source().begin.line), "",
                               std::string(e.description()));
  }
  return read_root(doc, name);
}

ImuCalibration read_calibration(const std::string& path) {
  std::string text, why;
  if (!read_bounded(path, kMaxCalibrationBytes, "calibration", text, why))
    throw CalibrationFileError(path, 0, "", why);
  return parse_calibration(text, path);
}

namespace {

// A NaN or infinite coefficient would be read back as an error at best and
// reach the samples at worst: refuse to write it.
void check_finite(const std::array<AxisFit, 3>& fits, const char* what) {
  for (int i = 0; i < 3; ++i) {
    bool ok = fits[i].covariance.allFinite();
    for (const double c : fits[i].c) ok = ok && std::isfinite(c);
    if (!ok)
      throw std::invalid_argument(std::string("calibration: ") + what + "." + kAxes[i] +
                                  " has a non-finite coefficient or covariance: not written");
  }
}

}  // namespace

void write_calibration(const ImuCalibration& cal, std::ostream& out) {
  check_finite(cal.accel, "paper.accel");
  check_finite(cal.gyro, "paper.gyro");
  check_finite(cal.accel_mfr, "manufacturer.accel");
  check_finite(cal.gyro_mfr, "manufacturer.gyro");
  if (!cal.accel_thermal.c.allFinite() || !cal.gyro_thermal.c.allFinite())
    throw std::invalid_argument("calibration: non-finite thermal coefficient: not written");
  out << std::setprecision(17);
  out << "# navd IMU calibration (docs/calibration.md)\nformat = " << kFormat
      << "\nserial = " << cal.serial << "\ndevice_model = " << quoted(cal.device_model)
      << "\ndate = " << quoted(cal.date) << '\n';
  if (cal.has_paper)
    write_model(out, "paper", cal.accel, cal.gyro, term_names(kAccelTerms.data(), kAccelTerms.size()),
                term_names(kGyroTerms.data(), kGyroTerms.size()));
  if (cal.has_manufacturer) {
    const std::string t = term_names(kManufacturerTerms.data(), kManufacturerTerms.size());
    write_model(out, "manufacturer", cal.accel_mfr, cal.gyro_mfr, t, t);
  }
  out << "\n[charge_injection]\nkappa = ";
  write_list(out, cal.kappa.begin(), cal.kappa.end());
  out << '\n';
  if (cal.has_accel_temp || cal.has_gyro_temp) {
    out << "\n[temperature]\n";
    if (cal.has_accel_temp) write_temperature(out, "accel", cal.accel_temp);
    if (cal.has_gyro_temp) write_temperature(out, "gyro", cal.gyro_temp);
  }
  if (cal.accel_thermal.order > 0 || cal.gyro_thermal.order > 0) {
    out << "\n[thermal]\nreference_C = " << cal.accel_thermal.T_ref_C << '\n';
    write_thermal_rows(out, "accel_coeff_mps2", cal.accel_thermal);
    write_thermal_rows(out, "gyro_coeff_radps", cal.gyro_thermal);
  }
}

void write_calibration_file(const ImuCalibration& cal, const std::string& path) {
  std::ostringstream text;  // first, so that a refused calibration leaves the file alone
  write_calibration(cal, text);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  out << text.str();
  out.flush();
  if (!out) throw std::runtime_error(path + ": write failed: " + std::strerror(errno));
}

}  // namespace navd::drv

#include "tools/cal/mag_cal_file.h"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace navd::cal {
namespace {

void row(std::ostream& o, const Eigen::VectorXd& v) {
  o << '[';
  for (Eigen::Index i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v(i);
  o << ']';
}

void matrix(std::ostream& o, const Eigen::MatrixXd& M) {
  o << '[';
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    o << (r ? ",\n  " : "");
    row(o, M.row(r).transpose());
  }
  o << "]\n";
}

[[noreturn]] void fail(const std::string& path, const toml::node* n, const std::string& key,
                       const std::string& why) {
  const int line = n ? static_cast<int>(n->source().begin.line) : 0;
  throw std::runtime_error(path + ":" + std::to_string(line > 0 ? line : 1) + ": key '" + key + "': " + why);
}

double number(const std::string& path, const toml::node& n, const std::string& key) {
  double v = 0.0;
  if (const auto* d = n.as_floating_point())
    v = d->get();
  else if (const auto* i = n.as_integer())
    v = static_cast<double>(i->get());
  else
    fail(path, &n, key, "expected a number");
  if (!std::isfinite(v)) fail(path, &n, key, "not a finite number");
  return v;
}

Eigen::Vector3d vector3(const std::string& path, const toml::node& n, const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) fail(path, &n, key, "expected an array of 3 numbers");
  return {number(path, (*a)[0], key), number(path, (*a)[1], key), number(path, (*a)[2], key)};
}

toml::table parse(const std::string& path) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.source().begin.line) + ": " +
                             std::string(e.description()));
  }
}

}  // namespace

void write_mag_calibration(const MagFit& f, const std::string& path) {
  const Eigen::Matrix3d S = f.soft_iron();
  if (!S.allFinite() || !f.b_nT.allFinite() || !f.covariance.allFinite())
    throw std::invalid_argument("magnetometer calibration has a non-finite value: not written");
  std::ostringstream o;
  o << std::setprecision(17)
    << "# navd magnetometer calibration (docs/calibration.md), written by navtool cal mag.\n"
    << "# [mag] holds the navd.toml keys: B_meas = soft_iron * B_true + hard_iron.\n"
    << "[mag]\nhard_iron_nT = ";
  row(o, f.b_nT);
  o << "\nsoft_iron = ";
  matrix(o, S);
  o << "\n# The fit: B_true = correction * (B_meas - hard_iron), correction symmetric;\n"
    << "# covariance of the parameters in `parameters` order (nT^2 for b, 1 for D).\n"
    << "[mag_fit]\nfield_nT = " << f.field_nT << "\nsamples = " << f.samples << "\nrejected = " << f.rejected
    << "\nnorm_rms_before_nT = " << f.norm_rms_before_nT << "\nnorm_rms_after_nT = " << f.norm_rms_after_nT
    << "\nflat = " << (f.flat ? "true" : "false") << "\ncorrection = ";
  matrix(o, f.D);
  o << "parameters = [";
  for (std::size_t k = 0; k < kMagParams.size(); ++k) o << (k ? ", " : "") << '"' << kMagParams[k] << '"';
  o << "]\nheld = [";
  bool first = true;
  for (std::size_t k = 0; k < kMagParams.size(); ++k)
    if (f.held[k]) o << (std::exchange(first, false) ? "" : ", ") << '"' << kMagParams[k] << '"';
  o << "]\ncovariance = ";
  matrix(o, f.covariance);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << o.str();
  if (!out.flush()) throw std::runtime_error(path + ": write failed");
}

bool is_mag_calibration(const std::string& path) {
  const toml::table t = parse(path);
  return t.contains("mag") && !t.contains("format");
}

MagCalibration read_mag_calibration(const std::string& path) {
  const toml::table t = parse(path);
  for (auto&& [k, n] : t)
    if (k != "mag" && k != "mag_fit")
      fail(path, &n, std::string(k.str()), "unknown: a magnetometer calibration has [mag] and [mag_fit]");
  const toml::table* mag = t["mag"].as_table();
  if (!mag) fail(path, nullptr, "mag", "missing: the [mag] table with hard_iron_nT and soft_iron");
  MagCalibration c;
  bool hard = false, soft = false;
  for (auto&& [k, n] : *mag) {
    const std::string key = "mag." + std::string(k.str());
    if (k == "hard_iron_nT") {
      c.hard_iron_nT = vector3(path, n, key);
      hard = true;
    } else if (k == "soft_iron") {
      const toml::array* rows = n.as_array();
      if (!rows || rows->size() != 3) fail(path, &n, key, "expected 3 rows of 3 numbers");
      for (int r = 0; r < 3; ++r) c.soft_iron.row(r) = vector3(path, (*rows)[r], key).transpose();
      if (std::abs(c.soft_iron.determinant()) < 1e-6) fail(path, &n, key, "must be invertible");
      soft = true;
    } else {
      fail(path, &n, key, "unknown key: [mag] of a calibration holds hard_iron_nT and soft_iron");
    }
  }
  if (!hard || !soft) fail(path, mag, hard ? "mag.soft_iron" : "mag.hard_iron_nT", "missing (required)");
  return c;
}

}  // namespace navd::cal

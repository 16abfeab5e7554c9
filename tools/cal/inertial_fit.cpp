#include "tools/cal/inertial_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace navd::cal {
namespace {

constexpr const char* kAxisNames[3] = {"x", "y", "z"};

// How a report names axis i of sensor s, before what it says of it.
std::string axis_label(Sensor s, int i) {
  return std::string(s == Sensor::Accel ? "accelerometer " : "gyro ") + kAxisNames[i] + ": ";
}

// Dropped first when the positions cannot separate them: the cross products
// and the highest powers, whose effect the others absorb on the table.
std::vector<int> drop_order(Sensor s) {
  const std::vector<int> paper = s == Sensor::Accel ? std::vector<int>{8, 6, 11, 10, 9, 4, 3, 2, 7, 5}
                                                    : std::vector<int>{11, 10, 9, 3, 2, 7, 5};
  const std::vector<int> terms = model_terms(s);
  std::vector<int> cols;
  for (const int t : paper)
    cols.push_back(static_cast<int>(std::find(terms.begin(), terms.end(), t) - terms.begin()));
  return cols;
}

// The total degree of each of the sensor's monomials (equation 2's order).
std::vector<int> degrees(Sensor s) {
  constexpr int kDegree[drv::kPolyTerms] = {0, 1, 2, 3, 4, 1, 2, 1, 2, 2, 2, 2};
  std::vector<int> d;
  for (const int t : model_terms(s)) d.push_back(kDegree[t]);
  return d;
}

const char* unit(Sensor s) { return s == Sensor::Accel ? "m/s^2" : "rad/s"; }

drv::Monomials monomials(const Eigen::Vector3d& v, int axis) {
  return drv::equation2_monomials(v(axis), v(drv::kOtherAxes[axis][0]), v(drv::kOtherAxes[axis][1]));
}

// The design matrix of an axis and the noise of its elements: the volts'
// standard error through each monomial (a step of one sigma per channel).
Eigen::MatrixXd design(const std::vector<Position>& pos, int axis, const std::vector<int>& terms,
                       Eigen::MatrixXd* noise = nullptr) {
  const auto rows = static_cast<Eigen::Index>(pos.size()), cols = static_cast<Eigen::Index>(terms.size());
  Eigen::MatrixXd A(rows, cols);
  if (noise) *noise = Eigen::MatrixXd::Zero(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const Eigen::Vector3d& v = pos[static_cast<std::size_t>(r)].v_V;
    const drv::Monomials m = monomials(v, axis);
    for (Eigen::Index j = 0; j < cols; ++j) A(r, j) = m[terms[static_cast<std::size_t>(j)]];
    if (!noise) continue;
    for (int c = 0; c < 3; ++c) {
      const drv::Monomials mc =
          monomials(v + pos[static_cast<std::size_t>(r)].v_sigma_V(c) * Eigen::Vector3d::Unit(c), axis);
      for (Eigen::Index j = 0; j < cols; ++j)
        (*noise)(r, j) += std::pow(mc[terms[static_cast<std::size_t>(j)]] - A(r, j), 2);
    }
  }
  if (noise) *noise = noise->cwiseSqrt();
  return A;
}

std::array<AxisResult, 3> fit_axes(const std::vector<Position>& pos, Sensor s) {
  const std::vector<int> terms = model_terms(s);
  const std::vector<std::string> names = term_names(s);
  const std::vector<int> mfr_terms{0, 1};
  std::array<AxisResult, 3> out;
  for (int i = 0; i < 3; ++i) {
    Eigen::VectorXd y(static_cast<Eigen::Index>(pos.size()));
    for (std::size_t r = 0; r < pos.size(); ++r) y(static_cast<Eigen::Index>(r)) = pos[r].truth(i);
    const std::string what = axis_label(s, i);
    try {
      Eigen::MatrixXd noise;
      const Eigen::MatrixXd A = design(pos, i, terms, &noise);
      out[i].paper = fit_linear(A, y, names, drop_order(s), noise, degrees(s));
      Eigen::MatrixXd noise_mfr;
      const Eigen::MatrixXd Am = design(pos, i, mfr_terms, &noise_mfr);
      out[i].mfr = fit_linear(Am, y, {"C0", "C1"}, {}, noise_mfr);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(what + e.what() +
                                  (s == Sensor::Accel
                                       ? "; tilt the table so that every axis sees several "
                                         "different accelerations (not all rotations about one axis)"
                                       : "; turn the table about each axis in turn, both ways, at "
                                         "several rates"));
    }
  }
  return out;
}

// Positions whose residual on some axis is beyond kPositionOutlierSigmas robust sigmas.
std::vector<std::size_t> outliers(const std::vector<Position>& pos, const std::array<AxisResult, 3>& f) {
  std::vector<std::size_t> bad;
  for (int i = 0; i < 3; ++i) {
    const Eigen::VectorXd& r = f[i].paper.residual;
    std::vector<double> a(r.data(), r.data() + r.size());
    for (double& x : a) x = std::abs(x);
    std::nth_element(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(a.size() / 2), a.end());
    const double robust = 1.4826 * a[a.size() / 2];
    for (std::size_t k = 0; k < pos.size(); ++k)
      if (std::abs(r(static_cast<Eigen::Index>(k))) > kPositionOutlierSigmas * robust && robust > 0.0 &&
          std::find(bad.begin(), bad.end(), k) == bad.end())
        bad.push_back(k);
  }
  std::sort(bad.begin(), bad.end());
  return bad;
}

drv::AxisFit axis_fit(const LinearFit& f) {
  drv::AxisFit a;
  a.c.assign(f.c.data(), f.c.data() + f.c.size());
  a.covariance = f.covariance;
  return a;
}

}  // namespace

std::vector<int> model_terms(Sensor s) {
  if (s == Sensor::Accel) return {drv::kAccelTerms.begin(), drv::kAccelTerms.end()};
  return {drv::kGyroTerms.begin(), drv::kGyroTerms.end()};
}

std::vector<std::string> term_names(Sensor s) {
  std::vector<std::string> n;
  for (const int t : model_terms(s)) n.push_back("C" + std::to_string(t));
  return n;
}

InertialResult fit_inertial(std::vector<Position> positions, Sensor sensor) {
  const std::size_t need = model_terms(sensor).size() + 1;
  if (positions.size() < need)
    throw std::invalid_argument(std::to_string(positions.size()) + " positions: equation " +
                                (sensor == Sensor::Accel ? "2" : "3") + " needs at least " +
                                std::to_string(need) + " (" + std::to_string(need - 1) +
                                " coefficients and one more for the residual variance)");
  InertialResult r;
  r.sensor = sensor;
  for (const Position& p : positions)
    if (p.rejected > 0)
      r.messages.push_back("position " + p.label() + ": " + std::to_string(p.rejected) + " of " +
                           std::to_string(p.samples) + " samples rejected as outliers");
  r.axes = fit_axes(positions, sensor);
  const std::vector<std::size_t> bad = outliers(positions, r.axes);
  if (!bad.empty() && positions.size() - bad.size() >= need) {
    std::vector<Position> kept;
    for (std::size_t k = 0; k < positions.size(); ++k) {
      if (std::find(bad.begin(), bad.end(), k) == bad.end()) {
        kept.push_back(positions[k]);
        continue;
      }
      r.left_out.push_back(positions[k]);
      char buf[160];
      std::snprintf(buf, sizeof buf, ": left out as an outlier (residual %.3g %s, > %.0f robust sigmas)",
                    std::max({std::abs(r.axes[0].paper.residual(k)), std::abs(r.axes[1].paper.residual(k)),
                              std::abs(r.axes[2].paper.residual(k))}),
                    unit(sensor), kPositionOutlierSigmas);
      r.messages.push_back("position " + positions[k].label() + buf);
    }
    positions = kept;
    r.axes = fit_axes(positions, sensor);
  }
  const std::vector<std::string> names = term_names(sensor);
  for (int i = 0; i < 3; ++i) {
    const std::string fixed = fixed_names(r.axes[i].paper, names);
    if (!fixed.empty())
      r.messages.push_back(axis_label(sensor, i) + fixed + " not identifiable from these positions: fixed at 0");
    for (const std::string& note : r.axes[i].paper.notes) r.messages.push_back(axis_label(sensor, i) + note);
  }
  r.positions = std::move(positions);
  return r;
}

void store(const InertialResult& r, drv::ImuCalibration& cal) {
  auto& paper = r.sensor == Sensor::Accel ? cal.accel : cal.gyro;
  auto& mfr = r.sensor == Sensor::Accel ? cal.accel_mfr : cal.gyro_mfr;
  for (int i = 0; i < 3; ++i) {
    paper[i] = axis_fit(r.axes[i].paper);
    mfr[i] = axis_fit(r.axes[i].mfr);
  }
  cal.has_paper = cal.has_manufacturer = true;
}

std::string describe(const InertialResult& r) {
  std::ostringstream o;
  const char* u = unit(r.sensor);
  const std::vector<std::string> names = term_names(r.sensor);
  char buf[256];
  o << (r.sensor == Sensor::Accel ? "Equation 2 (accelerometers)" : "Equation 3 (gyros)") << ", "
    << r.positions.size() << " positions\n";
  for (const std::string& m : r.messages) o << "  note: " << m << "\n";
  for (int i = 0; i < 3; ++i) {
    const AxisResult& a = r.axes[i];
    std::snprintf(buf, sizeof buf,
                  "axis %s: residual RMS %.3g %s (manufacturer model %.3g %s), condition number "
                  "%.3g (scaled columns)\n",
                  kAxisNames[i], a.paper.rms(), u, a.mfr.rms(), u, a.paper.condition);
    o << buf;
    const Eigen::VectorXd se = a.paper.standard_error();
    for (std::size_t j = 0; j < names.size(); ++j) {
      const auto k = static_cast<Eigen::Index>(j);
      if (a.paper.fitted[j])
        std::snprintf(buf, sizeof buf, "  %-4s %+.9e  +- %.2e\n", names[j].c_str(), a.paper.c(k), se(k));
      else
        std::snprintf(buf, sizeof buf, "  %-4s  0 (not identifiable: fixed)\n", names[j].c_str());
      o << buf;
    }
    const Eigen::VectorXd sm = a.mfr.standard_error();
    std::snprintf(buf, sizeof buf, "  manufacturer: bias %+.9e +- %.2e, scale %+.9e +- %.2e\n", a.mfr.c(0),
                  sm(0), a.mfr.c(1), sm(1));
    o << buf;
  }
  std::snprintf(buf, sizeof buf, "residuals per position (%s): paper x y z | manufacturer x y z\n", u);
  o << buf;
  for (std::size_t k = 0; k < r.positions.size(); ++k) {
    const auto e = static_cast<Eigen::Index>(k);
    std::snprintf(buf, sizeof buf, "  %-48s %+.2e %+.2e %+.2e | %+.2e %+.2e %+.2e\n",
                  r.positions[k].label().c_str(), r.axes[0].paper.residual(e), r.axes[1].paper.residual(e),
                  r.axes[2].paper.residual(e), r.axes[0].mfr.residual(e), r.axes[1].mfr.residual(e),
                  r.axes[2].mfr.residual(e));
    o << buf;
  }
  return o.str();
}

}  // namespace navd::cal

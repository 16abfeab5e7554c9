#include "tools/post/eval.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>

#include "core/units.h"
#include "filter/earth.h"
#include "filter/rotation.h"

namespace navd::post {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSameEpoch_s = 1e-9;

struct NavPoint {
  Geodetic pos;
  Eigen::Vector3d v_n_mps;
  Eigen::Quaterniond q_b_n;
};

Eigen::Quaterniond quat_of(const Eigen::Vector3d& rpy) {
  return Eigen::Quaterniond(euler_to_C_b_n(rpy.x(), rpy.y(), rpy.z()));
}

NavPoint point_of(const io::NavTable& t, std::size_t r) {
  return {t.position(r), t.v_n_mps(r), quat_of(t.rpy_rad(r))};
}

// Truth at time t_s, or nothing outside its span. `k` is the search start,
// advanced monotonically since the solution epochs increase.
std::optional<NavPoint> truth_at(const io::NavTable& truth, double t_s, std::size_t& k) {
  const std::size_t n = truth.rows();
  while (k + 1 < n && truth.t_s(k + 1) <= t_s) ++k;
  const double t0 = truth.t_s(k);
  if (std::abs(t_s - t0) <= kSameEpoch_s) return point_of(truth, k);
  if (k + 1 < n && std::abs(truth.t_s(k + 1) - t_s) <= kSameEpoch_s) return point_of(truth, k + 1);
  if (t_s < t0 || k + 1 >= n) return std::nullopt;
  const double a = (t_s - t0) / (truth.t_s(k + 1) - t0);
  const NavPoint p0 = point_of(truth, k), p1 = point_of(truth, k + 1);
  NavPoint p;
  p.pos.lat_rad = p0.pos.lat_rad + a * (p1.pos.lat_rad - p0.pos.lat_rad);
  p.pos.lon_rad = p0.pos.lon_rad + a * wrap_pi(p1.pos.lon_rad - p0.pos.lon_rad);
  p.pos.h_m = p0.pos.h_m + a * (p1.pos.h_m - p0.pos.h_m);
  p.v_n_mps = p0.v_n_mps + a * (p1.v_n_mps - p0.v_n_mps);
  p.q_b_n = p0.q_b_n.slerp(a, p1.q_b_n);
  return p;
}

// Column indices of a symmetric 9x9 covariance stored as P_i_j, i <= j.
struct CovarianceColumns {
  std::array<std::array<std::size_t, 9>, 9> idx{};

  Eigen::Matrix3d block(const io::NavTable& t, std::size_t row, int first) const {
    Eigen::Matrix3d P;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) P(i, j) = t(row, idx[first + i][first + j]);
    }
    return P;
  }
};

std::optional<CovarianceColumns> covariance_columns(const io::NavTable& sol) {
  std::size_t present = 0;
  std::string missing;
  CovarianceColumns c;
  for (int i = 0; i < 9; ++i) {
    for (int j = i; j < 9; ++j) {
      const auto k = sol.find(io::covariance_column(i, j));
      if (k) {
        ++present;
        c.idx[i][j] = c.idx[j][i] = *k;
      } else if (missing.empty()) {
        missing = io::covariance_column(i, j);
      }
    }
  }
  if (present == 0) return std::nullopt;
  if (!missing.empty()) {
    throw std::invalid_argument("solution has covariance columns but lacks " + missing +
                                " (all 45 P_i_j, i <= j, are needed)");
  }
  return c;
}

std::optional<std::array<std::size_t, 9>> sigma_columns(const io::NavTable& sol) {
  std::array<std::size_t, 9> idx{};
  for (std::size_t k = 0; k < 9; ++k) {
    const auto i = sol.find(io::nav_sigma_columns()[k]);
    if (!i) return std::nullopt;
    idx[k] = *i;
  }
  return idx;
}

// e^T P^-1 e, or NaN when P is not positive definite.
double nees(const Eigen::Matrix3d& P, const Eigen::Vector3d& e) {
  const Eigen::LLT<Eigen::Matrix3d> llt(P);
  if (llt.info() != Eigen::Success) return kNaN;
  return e.dot(llt.solve(e));
}

NeesStats nees_stats(const std::vector<EvalEpoch>& epochs, int k) {
  NeesStats s;
  std::size_t in_band = 0;
  double sum = 0.0;
  for (const auto& ep : epochs) {
    const double v = ep.nees[k];
    if (std::isnan(v)) continue;
    ++s.epochs;
    sum += v;
    in_band += v >= kNees3Low && v <= kNees3High;
  }
  s.mean = s.epochs ? sum / s.epochs : kNaN;
  s.fraction_in_band = s.epochs ? static_cast<double>(in_band) / s.epochs : kNaN;
  return s;
}

EvalEpoch epoch_error(const io::NavTable& sol, std::size_t r, const NavPoint& truth) {
  EvalEpoch ep;
  ep.t_s = sol.t_s(r);
  const Eigen::Vector3d dr_e =
      earth::geodetic_to_ecef(sol.position(r)) - earth::geodetic_to_ecef(truth.pos);
  ep.error.segment<3>(0) = earth::C_n_e(truth.pos.lat_rad, truth.pos.lon_rad).transpose() * dr_e;
  ep.error.segment<3>(3) = sol.v_n_mps(r) - truth.v_n_mps;
  const Eigen::Vector3d rpy_sol = sol.rpy_rad(r);
  const Eigen::Vector3d rpy_true = C_b_n_to_euler(truth.q_b_n.toRotationMatrix());
  for (int k = 0; k < 3; ++k) ep.error[6 + k] = kRadToDeg * wrap_pi(rpy_sol[k] - rpy_true[k]);
  ep.psi_rad = quat_log(quat_of(rpy_sol) * truth.q_b_n.conjugate());
  ep.sigma.setConstant(kNaN);
  ep.nees.setConstant(kNaN);
  return ep;
}
}  // namespace

const std::array<std::string, 9>& error_component_names() {
  static const std::array<std::string, 9> n = {"north_m", "east_m",   "down_m",
                                               "vn_mps",  "ve_mps",   "vd_mps",
                                               "roll_deg", "pitch_deg", "heading_deg"};
  return n;
}

EvalResult evaluate(const io::NavTable& truth, const io::NavTable& solution, double from_s) {
  if (!truth.has_nav_columns() || !solution.has_nav_columns()) {
    throw std::invalid_argument(std::string(truth.has_nav_columns() ? "solution" : "truth") +
                                " lacks the standard columns t_s, lat_deg, ..., yaw_deg");
  }
  if (truth.empty()) throw std::invalid_argument("truth has no epochs");
  EvalResult res;
  res.from_s = from_s;
  const auto sigma = sigma_columns(solution);
  const auto cov = covariance_columns(solution);
  res.has_sigma = sigma.has_value();
  res.has_covariance = cov.has_value();
  std::size_t k = 0;
  for (std::size_t r = 0; r < solution.rows(); ++r) {
    if (solution.t_s(r) < from_s) continue;
    const auto t = truth_at(truth, solution.t_s(r), k);
    if (!t) {
      ++res.outside_truth;
      continue;
    }
    EvalEpoch ep = epoch_error(solution, r, *t);
    if (sigma) {
      for (int c = 0; c < 9; ++c) ep.sigma[c] = solution(r, (*sigma)[c]);
    }
    if (cov) {
      ep.nees[0] = nees(cov->block(solution, r, 0), ep.error.segment<3>(0));
      ep.nees[1] = nees(cov->block(solution, r, 3), ep.error.segment<3>(3));
      ep.nees[2] = nees(cov->block(solution, r, 6), ep.psi_rad);
    }
    res.epochs.push_back(ep);
  }
  if (res.epochs.empty()) {
    throw std::runtime_error("no solution epoch from t_s = " + std::to_string(from_s) +
                             " on lies within the truth's time span");
  }
  const double n = static_cast<double>(res.epochs.size());
  for (int c = 0; c < 9; ++c) {
    ComponentStats& s = res.stats[c];
    double sum2 = 0.0, norm2 = 0.0;
    for (const auto& ep : res.epochs) {
      sum2 += ep.error[c] * ep.error[c];
      s.max_abs = std::max(s.max_abs, std::abs(ep.error[c]));
      norm2 += std::pow(ep.error[c] / ep.sigma[c], 2);
    }
    s.rms = std::sqrt(sum2 / n);
    s.normalised_rms = res.has_sigma ? std::sqrt(norm2 / n) : kNaN;
  }
  if (res.has_covariance) {
    res.nees_position = nees_stats(res.epochs, 0);
    res.nees_velocity = nees_stats(res.epochs, 1);
    res.nees_attitude = nees_stats(res.epochs, 2);
  }
  return res;
}

namespace {
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string json_nees(const NeesStats& s) {
  return "{\"mean\": " + json_number(s.mean) +
         ", \"fraction_in_band\": " + json_number(s.fraction_in_band) +
         ", \"epochs\": " + std::to_string(s.epochs) + "}";
}
}  // namespace

std::string to_json(const EvalResult& r) {
  std::string s = "{\"from_s\": " + json_number(r.from_s) +
                  ", \"epochs\": " + std::to_string(r.epochs.size()) +
                  ", \"outside_truth\": " + std::to_string(r.outside_truth) +
                  ", \"has_sigma\": " + (r.has_sigma ? "true" : "false") +
                  ", \"has_covariance\": " + (r.has_covariance ? "true" : "false") +
                  ", \"components\": {";
  for (std::size_t c = 0; c < 9; ++c) {
    const ComponentStats& st = r.stats[c];
    s += (c ? ", \"" : "\"") + error_component_names()[c] + "\": {\"rms\": " + json_number(st.rms) +
         ", \"max_abs\": " + json_number(st.max_abs) +
         ", \"normalised_rms\": " + json_number(st.normalised_rms) + "}";
  }
  s += "}, \"nees\": ";
  if (!r.has_covariance) return s + "null}";
  return s + "{\"position\": " + json_nees(r.nees_position) +
         ", \"velocity\": " + json_nees(r.nees_velocity) +
         ", \"attitude\": " + json_nees(r.nees_attitude) + "}}";
}

std::string format_table(const EvalResult& r) {
  char line[160];
  std::string s;
  std::snprintf(line, sizeof line, "%zu epochs evaluated from t = %.3f s (%zu outside the truth)\n",
                r.epochs.size(), r.from_s, r.outside_truth);
  s += line;
  std::snprintf(line, sizeof line, "%-12s %14s %14s %14s\n", "error", "rms", "max |e|",
                r.has_sigma ? "rms(e/sigma)" : "");
  s += line;
  for (std::size_t c = 0; c < 9; ++c) {
    const ComponentStats& st = r.stats[c];
    std::snprintf(line, sizeof line, "%-12s %14.6f %14.6f", error_component_names()[c].c_str(),
                  st.rms, st.max_abs);
    s += line;
    if (r.has_sigma) {
      std::snprintf(line, sizeof line, " %14.3f", st.normalised_rms);
      s += line;
    }
    s += "\n";
  }
  if (!r.has_covariance) return s;
  std::snprintf(line, sizeof line, "%-12s %14s %14s %14s\n", "NEES (3 dof)", "mean",
                "in 95% band", "epochs");
  s += line;
  const std::pair<const char*, const NeesStats*> rows[] = {
      {"position", &r.nees_position}, {"velocity", &r.nees_velocity}, {"attitude", &r.nees_attitude}};
  for (const auto& [name, st] : rows) {
    std::snprintf(line, sizeof line, "%-12s %14.3f %13.1f%% %14zu\n", name, st->mean,
                  100.0 * st->fraction_in_band, st->epochs);
    s += line;
  }
  return s;
}

}  // namespace navd::post

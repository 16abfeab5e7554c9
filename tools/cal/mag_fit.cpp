#include "tools/cal/mag_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace navd::cal {
namespace {

using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;
constexpr int kSym[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};  // D entries 3..8
constexpr int kDiag[3] = {3, 6, 8};                                           // D_xx D_yy D_zz

Vec9 pack(const Eigen::Vector3d& b, const Eigen::Matrix3d& D) {
  Vec9 p;
  p.head<3>() = b;
  for (int k = 0; k < 6; ++k) p(3 + k) = D(kSym[k][0], kSym[k][1]);
  return p;
}

void unpack(const Vec9& p, Eigen::Vector3d& b, Eigen::Matrix3d& D) {
  b = p.head<3>();
  for (int k = 0; k < 6; ++k) D(kSym[k][0], kSym[k][1]) = D(kSym[k][1], kSym[k][0]) = p(3 + k);
}

Eigen::MatrixXd sqrt_spd(const Eigen::MatrixXd& Q, const char* what) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Q);
  if (es.eigenvalues().minCoeff() <= 0.0)
    throw std::invalid_argument(std::string("the samples do not lie on an ") + what +
                                ": turn the magnetometer through more attitudes");
  return es.eigenvectors() * es.eigenvalues().cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
}

// The conic/quadric sum_j p_j phi_j(x) = 0 of the smallest eigenvalue of M^T M:
// returns Q (n x n), centre, with (x - c)^T Q (x - c) = 1.
void fit_quadric(const std::vector<Eigen::Vector3d>& x, const std::vector<int>& axes,
                 const std::vector<bool>& keep, Eigen::MatrixXd& Q, Eigen::VectorXd& centre) {
  const int n = static_cast<int>(axes.size());
  const int nq = n * (n + 1) / 2, np = nq + n + 1;
  Eigen::MatrixXd MtM = Eigen::MatrixXd::Zero(np, np);
  Eigen::VectorXd phi(np);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!keep[i]) continue;
    int k = 0;
    for (int a = 0; a < n; ++a)
      for (int b = a; b < n; ++b) phi(k++) = (a == b ? 1.0 : 2.0) * x[i](axes[a]) * x[i](axes[b]);
    for (int a = 0; a < n; ++a) phi(k++) = 2.0 * x[i](axes[a]);
    phi(k) = 1.0;
    MtM.selfadjointView<Eigen::Lower>().rankUpdate(phi);
  }
  MtM = MtM.selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(MtM);
  Eigen::VectorXd p = es.eigenvectors().col(0);
  Eigen::MatrixXd A(n, n);
  int k = 0;
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) A(a, b) = A(b, a) = p(k++);
  if (A.trace() < 0) {
    A = -A;
    p = -p;
  }
  const Eigen::VectorXd u = p.segment(nq, n);
  centre = -A.ldlt().solve(u);
  const double kk = centre.dot(A * centre) - p(np - 1);
  if (!(kk > 0.0) || !centre.allFinite())
    throw std::invalid_argument(n == 3 ? "the samples do not lie on an ellipsoid: turn the "
                                         "magnetometer through more attitudes"
                                       : "the samples do not lie on an ellipse");
  Q = A / kk;
}

struct Problem {
  const std::vector<Eigen::Vector3d>& x;
  const std::vector<bool>& keep;
  double f;  // target magnitude (scaled units)
};

// Residuals |D (x - b)| - f and the Jacobian's normal equations.
double normal_equations(const Problem& pr, const Vec9& p, Mat9& JtJ, Vec9& Jtr) {
  Eigen::Vector3d b;
  Eigen::Matrix3d D;
  unpack(p, b, D);
  JtJ.setZero();
  Jtr.setZero();
  double ssr = 0.0;
  Vec9 j;
  for (std::size_t i = 0; i < pr.x.size(); ++i) {
    if (!pr.keep[i]) continue;
    const Eigen::Vector3d u = pr.x[i] - b, y = D * u;
    const double ny = y.norm();
    const Eigen::Vector3d n = y / ny;
    const double r = ny - pr.f;
    j.head<3>() = -(D * n);
    for (int k = 0; k < 6; ++k) {
      const int a = kSym[k][0], c = kSym[k][1];
      j(3 + k) = a == c ? n(a) * u(a) : n(a) * u(c) + n(c) * u(a);
    }
    JtJ.selfadjointView<Eigen::Lower>().rankUpdate(j);
    Jtr += j * r;
    ssr += r * r;
  }
  JtJ = JtJ.selfadjointView<Eigen::Lower>();
  return ssr;
}

double ssr_at(const Problem& pr, const Vec9& p) {
  Eigen::Vector3d b;
  Eigen::Matrix3d D;
  unpack(p, b, D);
  double s = 0.0;
  for (std::size_t i = 0; i < pr.x.size(); ++i)
    if (pr.keep[i]) s += std::pow((D * (pr.x[i] - b)).norm() - pr.f, 2);
  return s;
}

// Levenberg-Marquardt on the parameters not held; returns iterations.
int levenberg_marquardt(const Problem& pr, const std::array<bool, 9>& held, Vec9& p) {
  double lambda = 1e-3;
  Mat9 JtJ;
  Vec9 Jtr;
  double ssr = normal_equations(pr, p, JtJ, Jtr);
  int it = 0;
  for (; it < 100; ++it) {
    Mat9 H = JtJ;
    Vec9 g = Jtr;
    for (int k = 0; k < 9; ++k) {
      H(k, k) *= 1.0 + lambda;
      if (held[k]) {
        H.row(k).setZero();
        H.col(k).setZero();
        H(k, k) = 1.0;
        g(k) = 0.0;
      }
    }
    const Vec9 step = -H.ldlt().solve(g);
    const Vec9 trial = p + step;
    const double s = ssr_at(pr, trial);
    if (std::isfinite(s) && s < ssr) {
      p = trial;
      const bool done = ssr - s <= 1e-12 * ssr || step.norm() <= 1e-12 * p.norm();
      ssr = normal_equations(pr, p, JtJ, Jtr);
      lambda = std::max(lambda / 10.0, 1e-12);
      if (done) break;
    } else {
      lambda *= 10.0;
      if (lambda > 1e12) break;
    }
  }
  return it + 1;
}

// Directions of the parameters not held that the data barely determine: the
// eigenvectors of the column-scaled J^T J with relative singular value below
// kWeakRatio, each named by its largest parameter.
std::vector<int> weak_parameters(const Mat9& JtJ, const std::array<bool, 9>& held) {
  std::vector<int> free;
  for (int k = 0; k < 9; ++k)
    if (!held[k]) free.push_back(k);
  const int n = static_cast<int>(free.size());
  Eigen::MatrixXd S(n, n);
  Eigen::VectorXd d(n);
  for (int a = 0; a < n; ++a) d(a) = std::sqrt(JtJ(free[a], free[a]));
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < n; ++c) S(a, c) = JtJ(free[a], free[c]) / (d(a) * d(c));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S);
  std::vector<int> weak;
  const double top = es.eigenvalues().maxCoeff();
  for (int e = 0; e < n; ++e) {
    if (std::sqrt(std::max(es.eigenvalues()(e), 0.0) / top) >= kWeakRatio) continue;
    Eigen::Index k;
    es.eigenvectors().col(e).cwiseAbs().maxCoeff(&k);
    weak.push_back(free[static_cast<std::size_t>(k)]);
  }
  return weak;
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

}  // namespace

MagFit fit_magnetometer(const std::vector<Eigen::Vector3d>& m, double F) {
  MagFit out;
  out.field_nT = F;
  if (!(F > 0.0) || !std::isfinite(F))
    throw std::invalid_argument("the reference field magnitude must be a positive number of nT");
  const int N = static_cast<int>(m.size());
  if (N < 50)
    throw std::invalid_argument(std::to_string(N) + " samples: need at least 50, over many attitudes");
  Eigen::Vector3d mu = Eigen::Vector3d::Zero();
  for (const auto& v : m) {
    if (!v.allFinite()) throw std::invalid_argument("a sample holds a non-finite value");
    mu += v / N;
  }
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& v : m) C += (v - mu) * (v - mu).transpose() / N;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pc(C);
  const Eigen::Vector3d spread = pc.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  if (spread(2) < 0.05 * F || spread(1) < 0.1 * spread(2))
    throw std::invalid_argument(
        fmt("the magnetometer was hardly turned (principal spreads %.0f, "
            "%.0f, %.0f nT): turn it through many headings",
            spread(2), spread(1), spread(0)));
  const double s = std::sqrt(C.trace());
  std::vector<Eigen::Vector3d> x(m.size());
  for (std::size_t i = 0; i < m.size(); ++i) x[i] = (m[i] - mu) / s;
  std::vector<bool> keep(m.size(), true);
  const Problem pr{x, keep, F / s};
  out.flat_ratio = spread(0) / spread(2);
  out.flat = out.flat_ratio < kFlatRatio;

  // Step 1.
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  if (!out.flat) {
    Eigen::MatrixXd Q;
    Eigen::VectorXd c;
    fit_quadric(x, {0, 1, 2}, keep, Q, c);
    b = c;
    D = pr.f * sqrt_spd(Q, "ellipsoid");
  } else {
    Eigen::Index k;
    pc.eigenvectors().col(0).cwiseAbs().maxCoeff(&k);
    out.vertical = static_cast<int>(k);
    const std::vector<int> h{(out.vertical + 1) % 3, (out.vertical + 2) % 3};
    Eigen::MatrixXd Q;
    Eigen::VectorXd c;
    fit_quadric(x, h, keep, Q, c);
    Eigen::MatrixXd D2 = sqrt_spd(Q, "ellipse");
    const double g = std::sqrt(D2.determinant());
    D2 /= g;
    const double radius = 1.0 / g, dz = 0.5 * D2.trace();
    for (int a = 0; a < 2; ++a) {
      b(h[a]) = c(a);
      for (int e = 0; e < 2; ++e) D(h[a], h[e]) = D2(a, e);
    }
    D(k, k) = dz;
    const double vertical = std::sqrt(std::max(pr.f * pr.f - radius * radius, 0.0)) / dz;
    // Of the two signs of the vertical field, the one with the smaller hard iron.
    b(k) = std::abs(mu(k) + s * vertical) < std::abs(mu(k) - s * vertical) ? vertical : -vertical;
    out.held[kDiag[k]] = true;
    const char* axis = "xyz";
    out.messages.push_back(fmt("the samples span a flat disc (vertical spread %.2f of the "
                               "horizontal, %.0f nT): a drive in circles at small tilt",
                               out.flat_ratio, spread(0)) +
                           std::string("; the ") + axis[k] + " scale and hard iron are barely separable: D_" +
                           axis[k] + axis[k] + fmt(" held at %.6f (the mean horizontal scale of the ellipse fit), b_", dz) +
                           axis[k] + " fitted with the vertical cross terms");
  }
  if (!D.allFinite() || !b.allFinite()) throw std::invalid_argument("step 1 failed: degenerate samples");
  Vec9 p = pack(b, D);

  // Step 2, with any further unobservable direction held, then once more without outliers.
  Mat9 JtJ;
  Vec9 Jtr;
  for (int pass = 0; pass < 2; ++pass) {
    out.iterations += levenberg_marquardt(pr, out.held, p);
    normal_equations(pr, p, JtJ, Jtr);
    const std::vector<int> weak = weak_parameters(JtJ, out.held);
    if (!weak.empty()) {
      for (const int k : weak) {
        out.held[k] = true;
        out.messages.push_back(std::string(kMagParams[k]) +
                               " is not observable from these samples: held at " +
                               fmt("%.6g", k < 3 ? mu(k) + s * p(k) : p(k)));
      }
      out.iterations += levenberg_marquardt(pr, out.held, p);
    }
    if (pass == 1) break;
    unpack(p, b, D);
    std::vector<double> r(m.size());
    for (std::size_t i = 0; i < x.size(); ++i) r[i] = std::abs((D * (x[i] - b)).norm() - pr.f);
    std::vector<double> sorted = r;
    std::nth_element(sorted.begin(), sorted.begin() + N / 2, sorted.end());
    const double limit = kMagOutlierSigmas * 1.4826 * sorted[N / 2];
    for (std::size_t i = 0; i < x.size(); ++i) keep[i] = r[i] <= limit;
    out.rejected = static_cast<int>(std::count(keep.begin(), keep.end(), false));
    if (out.rejected == 0) break;
    out.messages.push_back(std::to_string(out.rejected) + " samples rejected as outliers (norm residual > " +
                           fmt("%.0f robust sigmas, %.0f nT)", kMagOutlierSigmas, limit * s));
  }
  out.samples = N - out.rejected;
  normal_equations(pr, p, JtJ, Jtr);
  unpack(p, b, D);
  out.b_nT = mu + s * b;
  out.D = D;
  // Covariance of the free parameters: sigma^2 (J^T J)^-1, in nT for b.
  std::vector<int> free;
  for (int k = 0; k < 9; ++k)
    if (!out.held[k]) free.push_back(k);
  const int nf = static_cast<int>(free.size());
  Eigen::MatrixXd Jf(nf, nf);
  for (int a = 0; a < nf; ++a)
    for (int c = 0; c < nf; ++c) Jf(a, c) = JtJ(free[a], free[c]);
  double ssr = ssr_at(pr, p), ssr0 = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (keep[i]) ssr0 += std::pow(m[i].norm() - F, 2);
  const double sigma2 = ssr / (out.samples - nf);
  const Eigen::MatrixXd cov = sigma2 * Jf.ldlt().solve(Eigen::MatrixXd::Identity(nf, nf));
  for (int a = 0; a < nf; ++a)
    for (int c = 0; c < nf; ++c)
      out.covariance(free[a], free[c]) = cov(a, c) * (free[a] < 3 ? s : 1.0) * (free[c] < 3 ? s : 1.0);
  out.norm_rms_before_nT = std::sqrt(ssr0 / out.samples);
  out.norm_rms_after_nT = s * std::sqrt(ssr / out.samples);
  if (!out.D.allFinite() || !out.b_nT.allFinite() || !out.covariance.allFinite() ||
      std::abs(out.D.determinant()) < 1e-6)
    throw std::invalid_argument("the fit did not converge to a usable calibration (degenerate samples)");
  return out;
}

std::string describe(const MagFit& f) {
  std::ostringstream o;
  o << "Two-step magnetometer calibration, " << f.samples << " samples, reference field "
    << fmt("%.1f nT", f.field_nT) << ", " << f.iterations << " LM iterations\n";
  for (const std::string& m : f.messages) o << "  note: " << m << "\n";
  Vec9 p = pack(f.b_nT, f.D);
  for (int k = 0; k < 9; ++k) {
    if (f.held[k])
      o << "  " << kMagParams[k] << fmt(k < 3 ? "  %+10.1f nT (held)\n" : "  %+.6f (held)\n", p(k));
    else
      o << "  " << kMagParams[k]
        << fmt(k < 3 ? "  %+10.1f nT +- %.1f\n" : "  %+.6f +- %.2e\n", p(k), std::sqrt(f.covariance(k, k)));
  }
  o << fmt("norm residual RMS: %.1f nT before, %.1f nT after\n", f.norm_rms_before_nT, f.norm_rms_after_nT);
  return o.str();
}

}  // namespace navd::cal

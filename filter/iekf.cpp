#include "filter/iekf.h"

#include <cmath>
#include <stdexcept>

namespace navd {

const char* meas_type_name(MeasType t) {
  static const char* const names[kMeasTypeCount] = {"gps_pos", "gps_vel", "mag",  "mag_heading",
                                                     "zupt",    "zaru",    "nhc", "temperature"};
  const int i = static_cast<int>(t);
  return i >= 0 && i < kMeasTypeCount ? names[i] : "?";
}

IteratedUpdate::IteratedUpdate(const StateLayout& L, int max_iterations, double convergence_tol)
    : L_(L), max_iterations_(max_iterations), tol_(convergence_tol) {
  if (max_iterations < 1) throw std::invalid_argument("filter.max_iterations must be at least 1");
  if (!(convergence_tol >= 0.0)) throw std::invalid_argument("filter.convergence_tol must be >= 0");
}

int IteratedUpdate::evaluate(const FilterState& x, const MeasurementModel* const* models, int count,
                             const bool* use, MeasVector& r, JacobianMatrix& H, MeasMatrix* R) const {
  int m = 0;
  for (int k = 0; k < count; ++k)
    if (use[k]) m += models[k]->dim();
  r.setZero(m);
  H.setZero(m, L_.n());
  if (R) R->setZero(m, m);
  int row = 0;
  for (int k = 0; k < count; ++k) {
    if (!use[k]) continue;
    models[k]->evaluate(x, row, r, H);
    if (R) models[k]->noise(row, *R);
    row += models[k]->dim();
  }
  return m;
}

UpdateStats IteratedUpdate::update(FilterState& x, StateMatrix& P, const MeasurementModel* const* models,
                                   int count, const double* gate) const {
  UpdateStats st;
  st.models = count;
  const int n = L_.n();
  const int ia = L_.at(Block::Att);

  // Gate each model on its own innovation at the prior.
  std::array<bool, kMaxModelsPerEpoch> all{}, use{};
  all.fill(true);
  MeasVector r;
  JacobianMatrix H;
  MeasMatrix R;
  evaluate(x, models, count, all.data(), r, H, &R);
  // The models' innovation covariances are the diagonal blocks of one
  // H P H^T: two products for the batch instead of two per model.
  JacobianMatrix HP;
  HP.noalias() = H * P;
  MeasMatrix HPHt;
  HPHt.noalias() = HP * H.transpose();
  int row = 0, accepted = 0;
  for (int k = 0; k < count; ++k) {
    const int d = models[k]->dim();
    MeasMatrix S = HPHt.block(row, row, d, d) + R.block(row, row, d, d);
    Eigen::LLT<MeasMatrix> llt(S);
    ModelOutcome& o = st.outcome[k];
    o.type = models[k]->type();
    o.dim = d;
    o.nis = llt.info() == Eigen::Success ? r.segment(row, d).dot(llt.solve(r.segment(row, d))) : INFINITY;
    o.accepted = std::isfinite(o.nis) && (gate[k] <= 0.0 || o.nis <= gate[k]);
    const double c = models[k]->huber_nis();
    o.weight = o.accepted && c > 0.0 && o.nis > c ? std::sqrt(c / o.nis) : 1.0;
    if (o.weight < 1.0) R.block(row, row, d, d) /= o.weight;
    use[k] = o.accepted;
    accepted += o.accepted;
    row += d;
  }
  if (accepted == 0) return st;

  // The first iterate is the prior, where the gating has already evaluated
  // every model and formed H P and H P H^T: the accepted models' rows of
  // those are the first iteration's, which then forms no product of its own.
  Eigen::Matrix<int, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxMeasurements, 1> rows(r.size());
  int m = 0;
  for (int k = 0, row0 = 0; k < count; row0 += models[k]->dim(), ++k)
    if (use[k])
      for (int j = 0; j < models[k]->dim(); ++j) rows(m++) = row0 + j;
  rows.conservativeResize(m);
  MeasVector r_i = r(rows);
  JacobianMatrix Ht = H(rows, Eigen::all);
  const MeasMatrix R_a = R(rows, rows);
  GainMatrix PHt = HP(rows, Eigen::all).transpose();
  MeasMatrix S = HPHt(rows, rows) + R_a;

  const FilterState prior = x;
  // Convergence is judged in units of each state's prior sigma: an absolute
  // test on the mixed-unit step cannot pass where the ECEF position's
  // rounding (~1e-9 m at 6.4e6 m) is above the tolerance.
  const StateVector inv_sigma = P.diagonal().cwiseSqrt().cwiseInverse();
  StateVector d_i = StateVector::Zero(n);
  GainMatrix K;
  for (int it = 0; it < max_iterations_; ++it) {
    if (it > 0) {
      evaluate(x, models, count, use.data(), r_i, H, nullptr);
      Ht = H;
      Ht.middleCols<3>(ia) = H.middleCols<3>(ia) * so3_left_jacobian(d_i.segment<3>(ia));
      PHt.noalias() = P * Ht.transpose();
      S.noalias() = Ht * PHt;
      S += R_a;
    }
    const MeasVector nu = r_i + Ht * d_i;
    Eigen::LLT<MeasMatrix> llt(S);
    if (llt.info() != Eigen::Success) {
      st.numerical_fault = true;
      x = prior;
      return st;
    }
    K = llt.solve(PHt.transpose()).transpose();
    for (int b = 0; b < kBlockCount; ++b)
      if (consider_[b] && L_.has(static_cast<Block>(b)))
        K.middleRows(L_.at(static_cast<Block>(b)), block_size(static_cast<Block>(b))).setZero();
    const StateVector d_next = K * nu;
    if (!d_next.allFinite()) {
      st.numerical_fault = true;
      x = prior;
      return st;
    }
    st.iterations = it + 1;
    const double step = (d_next - d_i).cwiseProduct(inv_sigma).cwiseAbs().maxCoeff();
    d_i = d_next;
    x = boxplus(prior, d_i, L_);
    if (step <= tol_) {
      st.converged = true;
      break;
    }
  }

  // Joseph form (I - K Ht) P (I - K Ht)^T + K R K^T, expanded with the
  // products the last iteration already formed, P Ht^T and S = Ht P Ht^T + R:
  //   P - K (P Ht^T)^T - (P Ht^T) K^T + K S K^T
  // (valid for any K, as the product form is), three n x m products instead
  // of two n x n x n ones.
  StateMatrix KPHt;
  KPHt.noalias() = K * PHt.transpose();
  GainMatrix KS;
  KS.noalias() = K * S;
  StateMatrix Pn = P - KPHt - KPHt.transpose();
  Pn.noalias() += KS * K.transpose();
  // Reset to the posterior's tangent space: only the attitude rows and
  // columns change, so G P G^T is formed on those alone.
  const Eigen::Matrix3d J = so3_left_jacobian(d_i.segment<3>(ia));
  Pn.middleRows<3>(ia) = (J * Pn.middleRows<3>(ia)).eval();
  Pn.middleCols<3>(ia) = (Pn.middleCols<3>(ia) * J.transpose()).eval();
  P = Pn;
  P = 0.5 * (P + P.transpose()).eval();
  return st;
}

}  // namespace navd

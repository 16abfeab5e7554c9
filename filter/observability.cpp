#include "filter/observability.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace navd {
namespace {

std::int64_t grid_cell(std::int64_t t_ns, std::int64_t chunk_ns) {
  return t_ns >= 0 ? t_ns / chunk_ns : -((-t_ns - 1) / chunk_ns) - 1;
}

}  // namespace

GramianAccumulator::GramianAccumulator(const StateMatrix& S, double chunk_s)
    : S_(S), chunk_ns_(static_cast<std::int64_t>(std::llround(chunk_s * 1e9))) {
  if (S.rows() != S.cols() || S.rows() == 0)
    throw std::invalid_argument("observability: the scaling S must be square and not empty");
  if (!(chunk_s > 0.0) || chunk_ns_ <= 0)
    throw std::invalid_argument("observability: the chunk length must be positive");
  const Eigen::FullPivLU<Eigen::MatrixXd> lu{Eigen::MatrixXd(S_)};
  if (!lu.isInvertible()) throw std::invalid_argument("observability: the scaling S is singular");
  S_inv_ = lu.inverse();
}

void GramianAccumulator::on_transition(std::int64_t t_ns, const StateMatrix& Phi) {
  const int n = this->n();
  const std::int64_t cell = grid_cell(t_ns, chunk_ns_);
  if (open_ && cell != cell_) close_chunk();
  if (!open_) {
    open_ = true;
    cell_ = cell;
    cur_.t0_ns = chunks_.empty() ? t_ns : chunks_.back().t1_ns;
    cur_.measurement_epochs = 0;
    cur_.G.plain.setZero(n, n);
    cur_.G.info.setZero(n, n);
    Phi_x_.setIdentity(n, n);
  }
  Phi_x_ = Phi * Phi_x_;
  cur_.t1_ns = t_ns;
}

void GramianAccumulator::on_measurement(std::int64_t t_ns, const JacobianMatrix& H, const MeasMatrix& R) {
  if (!open_ || H.rows() == 0) return;
  cur_.t1_ns = t_ns;
  const JacobianMatrix M = H * Phi_x_ * S_;  // the rows of y_k = H_k Phi(k|t0) S z(t0)
  cur_.G.plain.noalias() += M.transpose() * M;
  const Eigen::LLT<MeasMatrix> llt(R);
  if (llt.info() != Eigen::Success) return;
  const JacobianMatrix W = llt.matrixL().solve(M);  // R^-1/2 rows: R^-1 = L^-T L^-1
  cur_.G.info.noalias() += W.transpose() * W;
  ++cur_.measurement_epochs;
}

void GramianAccumulator::close_chunk() {
  cur_.Phi = S_inv_ * Phi_x_ * S_;
  chunks_.push_back(cur_);
  open_ = false;
}

void GramianAccumulator::finish() {
  if (open_) close_chunk();
}

GramianPair combine_chunks(const std::vector<GramianChunk>& chunks, std::size_t begin, std::size_t end) {
  if (begin >= end || end > chunks.size())
    throw std::invalid_argument("observability: no chunks to combine (an empty window)");
  const int n = static_cast<int>(chunks[begin].Phi.rows());
  GramianPair Y{StateMatrix::Zero(n, n), StateMatrix::Zero(n, n)};
  for (std::size_t c = begin; c < end; ++c) {
    const Eigen::FullPivLU<Eigen::MatrixXd> lu{Eigen::MatrixXd(chunks[c].Phi)};
    if (!lu.isInvertible()) throw std::invalid_argument("observability: a singular transition");
    const StateMatrix A = lu.inverse();
    Y.plain = A.transpose() * (Y.plain + chunks[c].G.plain) * A;
    Y.info = A.transpose() * (Y.info + chunks[c].G.info) * A;
  }
  return Y;
}

GramianAnalysis analyse_gramian(const StateMatrix& G, double threshold) {
  if (!(threshold >= 0.0 && std::isfinite(threshold)))
    throw std::invalid_argument("observability: the rank threshold must be finite and not negative");
  const int n = static_cast<int>(G.rows());
  const Eigen::MatrixXd Gs = 0.5 * (Eigen::MatrixXd(G) + Eigen::MatrixXd(G).transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Gs);
  GramianAnalysis a;
  a.sv.resize(n);
  a.directions.resize(n, n);
  for (int i = 0; i < n; ++i) {  // the solver sorts increasing
    a.sv(i) = std::max(0.0, es.eigenvalues()(n - 1 - i));
    a.directions.col(i) = es.eigenvectors().col(n - 1 - i);
  }
  for (int i = 0; i < n; ++i)
    if (a.sv(i) > threshold) ++a.rank;
  a.condition = a.sv(n - 1) > 0.0 ? a.sv(0) / a.sv(n - 1) : std::numeric_limits<double>::infinity();
  a.variance_ratio = (Eigen::MatrixXd::Identity(n, n) + Gs).ldlt().solve(Eigen::MatrixXd::Identity(n, n)).diagonal();
  return a;
}

}  // namespace navd

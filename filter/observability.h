// The observability Gramian of the filter's own linearization (paper,
// section 4, equation 4):
//
//   G = sum_k Phi(k+1|0)^T H_k^T H_k Phi(k+1|0)            ("plain")
//   G = sum_k Phi(k+1|0)^T H_k^T R_k^-1 H_k Phi(k+1|0)     ("info", the
//       Fisher information about the state with no process noise)
//
// in scaled coordinates z, dx = S z, where S's columns are the prior's
// one-sigma directions: the info form is then the information the
// measurements add relative to the prior's (which is the identity), so an
// eigenvalue of 1 means "as much as the prior knew".
//
// Long products Phi(k+1|0) (600 s at 200 Hz) lose precision, so the run is
// cut into chunks of at most chunk_s: within a chunk the product and the
// Gramian referred to the chunk's start are accumulated; chunks are then
// combined in information form, each carried forward by its own transition
// (Y <- A^T (Y + G_c) A, A = Phi_c^-1), which refers the result to the state
// at the end of the last chunk. That Gramian is Phi(end|0)^-T G Phi(end|0)^-1
// for the G of equation 4: the same rank and unobservable subspace (mapped by
// the transition), and it does not depend on where the chunks are cut.
// Reference: Maybeck, Stochastic Models, Estimation and Control, vol. 1,
// sec. 5.7 (information form); Goshen-Meskin and Bar-Itzhack, IEEE TAES 28(4),
// 1992 (piece-wise constant systems).
#pragma once

#include <cstdint>
#include <vector>

#include "filter/navigator.h"

namespace navd {

/// The two forms of the Gramian, over the same steps.
struct GramianPair {
  StateMatrix plain;  // H^T H: each row in its measurement's own SI unit
  StateMatrix info;   // H^T R^-1 H: information relative to the prior
};

/// One chunk of the run: its transition (scaled) and its Gramians referred to
/// the state at its start.
struct GramianChunk {
  std::int64_t t0_ns = 0, t1_ns = 0;
  StateMatrix Phi;  // z(t1) = Phi z(t0)
  GramianPair G;
  int measurement_epochs = 0;
};

/// Records the chunks of a run as the filter hands out its linearization.
class GramianAccumulator : public LinearizationObserver {
 public:
  /// S: the n x n scaling, dx = S z (invertible; throws std::invalid_argument
  /// otherwise). chunk_s > 0: the longest product kept; chunks end on the
  /// grid of multiples of chunk_s in sample time.
  GramianAccumulator(const StateMatrix& S, double chunk_s);

  void on_transition(std::int64_t t_ns, const StateMatrix& Phi) override;
  void on_measurement(std::int64_t t_ns, const JacobianMatrix& H, const MeasMatrix& R) override;

  /// Closes the open chunk (call once the run has ended).
  void finish();
  const std::vector<GramianChunk>& chunks() const { return chunks_; }
  int n() const { return static_cast<int>(S_.rows()); }

 private:
  void close_chunk();

  StateMatrix S_, S_inv_;
  std::int64_t chunk_ns_;
  bool open_ = false;
  std::int64_t cell_ = 0;  // the chunk grid cell of the open chunk
  GramianChunk cur_;
  StateMatrix Phi_x_;  // unscaled product since the chunk's start
  std::vector<GramianChunk> chunks_;
};

/// The Gramians of chunks [begin, end) combined in information form,
/// referred to the state at the end of the last one. Throws
/// std::invalid_argument for an empty range or a singular transition.
GramianPair combine_chunks(const std::vector<GramianChunk>& chunks, std::size_t begin, std::size_t end);

/// What a Gramian says: eigenvalues (= singular values of the symmetric
/// Gramian) in decreasing order with their unit directions as columns.
struct GramianAnalysis {
  Eigen::VectorXd sv;
  Eigen::MatrixXd directions;
  int rank = 0;          // singular values above the threshold
  double condition = 0;  // largest / smallest; infinite when the smallest is 0
  /// Per state, the posterior over prior variance of a noise-free filter
  /// with this information, diag((I + G)^-1): meaningful for the info form.
  Eigen::VectorXd variance_ratio;
};

/// threshold >= 0: the rank counts singular values above it (absolute: the
/// caller states it, e.g. 1e-9 x the largest for the plain form, 1 = the
/// prior's information for the info form). Throws std::invalid_argument for
/// a negative or non-finite threshold.
GramianAnalysis analyse_gramian(const StateMatrix& G, double threshold);

}  // namespace navd

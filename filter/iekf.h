// The iterated EKF measurement update of one epoch's batch of measurements.
//
// Iterating in the prior's tangent space, x_i = x_prior (+) d_i, each step is
// a Gauss-Newton step on the MAP cost
//   |d|^2_{P^-1} + |z - h(x_prior (+) d)|^2_{R^-1}:
//   Ht_i = H(x_i) J(d_i)                  (J: SO(3) left Jacobian on attitude)
//   nu_i = z (-) h(x_i) + Ht_i d_i         (= z - h(x_i) - Ht_i (0 - d_i))
//   d_{i+1} = K_i nu_i,  K_i = P Ht_i^T (Ht_i P Ht_i^T + R)^-1
// so a converged update is the MAP estimate, and one iteration is the EKF.
// The covariance takes the Joseph form with the last gain, then the reset
// Jacobian J(d) that moves it to the posterior's tangent space.
// References: Bell & Cathey, "The iterated Kalman filter update as a
// Gauss-Newton method", IEEE TAC 38(2), 1993; Sola, "Quaternion kinematics
// for the error-state Kalman filter", 2017, sec. 6.3.
#pragma once

#include <array>

#include "filter/measurement.h"

namespace navd {

constexpr int kMaxModelsPerEpoch = 8;

/// What became of one model of the batch.
struct ModelOutcome {
  MeasType type = MeasType::GpsPos;
  int dim = 0;
  double nis = 0.0;  // normalised innovation squared at the prior
  bool accepted = false;
  double weight = 1.0;  // Huber weight: R was divided by it (< 1: down-weighted)
};

struct UpdateStats {
  int iterations = 0;
  bool converged = false;
  bool numerical_fault = false;  // the update was skipped
  int models = 0;
  std::array<ModelOutcome, kMaxModelsPerEpoch> outcome{};
};

class IteratedUpdate {
 public:
  /// Iterates until no state's step changes by more than convergence_tol of
  /// its prior sigma (max over the states k of |d_{i+1,k} - d_{i,k}| /
  /// sqrt(P_kk)), at most max_iterations times.
  IteratedUpdate(const StateLayout& L, int max_iterations, double convergence_tol);

  /// Gates each model on its own NIS at the prior against gate[k] (<= 0: no
  /// gate), fuses the accepted ones as one batch into (x, P). An accepted
  /// model whose NIS is above its huber_nis() c is fused with R / w,
  /// w = sqrt(c / NIS): Huber's weight on the Mahalanobis norm of the
  /// innovation, so a fix that the model's noise does not explain moves the
  /// state by a bounded amount instead of all or nothing (Huber, "Robust
  /// statistics", 1981; Karlgaard & Schaub, "Huber-based divided difference
  /// filtering", JGCD 30(3), 2007).
  UpdateStats update(FilterState& x, StateMatrix& P, const MeasurementModel* const* models, int count,
                     const double* gate) const;

  /// Block b as a consider state (Schmidt): its uncertainty enters every
  /// innovation covariance and its correlations are updated, but its value
  /// and variance are not (the gain's rows are zero; the Joseph form holds
  /// for any gain). For states the motion does not yet make observable.
  void set_consider(Block b, bool on) { consider_[static_cast<int>(b)] = on; }

 private:
  int evaluate(const FilterState& x, const MeasurementModel* const* models, int count, const bool* use,
               MeasVector& r, JacobianMatrix& H, MeasMatrix* R) const;

  StateLayout L_;
  std::array<bool, kBlockCount> consider_{};
  int max_iterations_;
  double tol_;
};

}  // namespace navd

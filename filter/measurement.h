// The interface every measurement model offers the iterated update: its
// residual and Jacobian at any iterate of the state, and its noise.
#pragma once

#include "filter/filter_state.h"

namespace navd {

enum class MeasType : int { GpsPos, GpsVel, MagVector, MagHeading, Zupt, Zaru, Nhc, Temperature, Count };

constexpr int kMeasTypeCount = static_cast<int>(MeasType::Count);

const char* meas_type_name(MeasType t);

class MeasurementModel {
 public:
  virtual ~MeasurementModel() = default;
  virtual MeasType type() const = 0;
  virtual int dim() const = 0;
  /// Writes rows [row, row + dim()) of the residual r = z (-) h(x) and of the
  /// Jacobian H = dh/d(dx) at x (H's columns: the layout's n states; the
  /// caller zeroes H first).
  virtual void evaluate(const FilterState& x, int row, MeasVector& r, JacobianMatrix& H) const = 0;
  /// Writes the dim() x dim() noise covariance at (row, row) of R.
  virtual void noise(int row, MeasMatrix& R) const = 0;
  /// NIS above which the update down-weights the model (Huber); 0: never.
  virtual double huber_nis() const { return 0.0; }
};

/// A model with the same noise variance on each of its Dim rows.
template <int Dim>
class IsotropicNoiseModel : public MeasurementModel {
 public:
  int dim() const override { return Dim; }
  void noise(int row, MeasMatrix& R) const override {
    R.template block<Dim, Dim>(row, row) = var_ * Eigen::Matrix<double, Dim, Dim>::Identity();
  }

 protected:
  void set_sigma(double sigma) { var_ = sigma * sigma; }

 private:
  double var_ = 1.0;
};

}  // namespace navd

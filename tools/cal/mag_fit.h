// The two-step magnetometer calibration of Elkaim and Gebre-Egziabher (Lorga
// et al.'s ref. [6]; Gebre-Egziabher et al., "Calibration of strapdown
// magnetometers in magnetic field domain", J. Aerosp. Eng. 19(2), 2006): no
// attitude reference, only the field's magnitude F at the site.
//
// Model: the true field B = D (m - b), b the hard iron (nT), D the symmetric
// correction of scale factors, non-orthogonality and soft iron (a triangular
// or general D leaves a rotation that only heading would see; the symmetric
// one leaves none). navd's [mag] keys take hard_iron_nT = b, soft_iron = D^-1.
// Step 1: the ellipsoid (m - b)^T Q (m - b) = 1 by linear least squares on its
// ten quadric coefficients (the eigenvector of the smallest eigenvalue of
// M^T M, on centred and scaled data), D0 = F sqrt(Q). Step 2: Levenberg-
// Marquardt on b and the six entries of D minimising sum (|D (m_i - b)| - F)^2.
//
// Vehicle case (Fig. 5, a drive in circles at small tilt): when the samples
// span a flat disc (smallest principal spread below kFlatRatio of the
// largest), the axis closest to the disc's normal is the vertical one; its
// scale D_kk and the field's split into horizontal and vertical cannot be
// told apart from the hard iron b_k. Step 1 is then an ellipse fit in the
// horizontal axes, D_kk is held at the ellipse's mean horizontal scale, b_k starts from
// F and the ellipse's radius (the smaller hard iron of the two signs), and
// step 2 fits everything else, cross terms to the vertical channel included.
// Any other direction the data leave unobservable (relative singular value of
// the scaled Jacobian below kWeakRatio) is held at its step-1 value and named.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

namespace navd::cal {

constexpr double kFlatRatio = 0.25;
constexpr double kWeakRatio = 1e-4;
constexpr double kMagOutlierSigmas = 8.0;

/// Parameter order of MagFit::covariance and held.
constexpr std::array<const char*, 9> kMagParams{"b_x",  "b_y",  "b_z",  "D_xx", "D_xy",
                                                "D_xz", "D_yy", "D_yz", "D_zz"};

struct MagFit {
  Eigen::Vector3d b_nT = Eigen::Vector3d::Zero();
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();
  std::array<bool, 9> held{};
  bool flat = false;      // the vehicle case
  int vertical = -1;      // its vertical axis
  double flat_ratio = 0;  // smallest / largest principal spread
  double field_nT = 0;
  int samples = 0, rejected = 0, iterations = 0;
  double norm_rms_before_nT = 0, norm_rms_after_nT = 0;
  std::vector<std::string> messages;

  Eigen::Vector3d apply(const Eigen::Vector3d& m_nT) const { return D * (m_nT - b_nT); }
  Eigen::Matrix3d soft_iron() const { return D.inverse(); }
};

/// Throws std::invalid_argument when the samples cannot be calibrated (too
/// few, not turned, no ellipsoid), naming why. Never returns a non-finite value.
MagFit fit_magnetometer(const std::vector<Eigen::Vector3d>& m_nT, double field_nT);

/// The report: parameters with standard errors, held terms, norm residuals.
std::string describe(const MagFit& f);

}  // namespace navd::cal

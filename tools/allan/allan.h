// Overlapping Allan deviation of a uniformly sampled rate signal and the
// fit of its three classic noise terms (IEEE Std 952-1997, annex C;
// El-Sheimy, Hou & Niu, "Analysis and modeling of inertial sensors using
// Allan variance", IEEE TIM 57(1), 2008):
//   AVAR(tau) = N^2 / tau + (2 ln 2 / pi) B^2 + K^2 tau / 3,
// N the white noise (angle or velocity random walk: the -1/2 line read at
// tau = 1 s), B the bias instability (the flat line is 0.664 B) and K the
// rate random walk (the +1/2 line read at tau = 3 s). Units follow the input:
// a rate in rad/s gives N in rad/sqrt(s), B in rad/s, K in rad/s/sqrt(s).
#pragma once

#include <cstddef>
#include <vector>

namespace navd::allan {

/// The Allan deviation at octave-spaced cluster times tau = m tau0,
/// m = 1, 2, 4, ... while m <= N / 8 (at least eight clusters).
struct AllanCurve {
  std::vector<double> tau_s;
  std::vector<double> adev;
  std::vector<double> clusters;  // N / m: independent clusters behind each point
};

/// Overlapping Allan deviation of samples y (any unit) taken every tau0_s,
///   AVAR(m tau0) = sum_k (ybar_{k+m} - ybar_k)^2 / (2 (N - 2m + 1)),
/// with ybar_k the mean of y_k .. y_{k+m-1}. O(N) per cluster time through
/// prefix sums of y minus its mean. Throws std::invalid_argument for fewer
/// than 8 samples or tau0_s <= 0.
AllanCurve overlapping_adev(const std::vector<double>& y, double tau0_s);

/// The fitted noise terms and the measured slopes of one curve.
struct NoiseFit {
  double white = 0.0;              // N: unit*sqrt(s) (ARW, VRW)
  double bias_instability = 0.0;   // B: unit
  double rate_random_walk = 0.0;   // K: unit/sqrt(s)
  double tau_min_s = 0.0;          // where the fitted curve is lowest (the flat part)
  double adev_min = 0.0;           // lowest measured Allan deviation
  // Least-squares slopes of log(adev) over log(tau): over tau <= 1 s (white
  // noise: -1/2) and beyond tau_min_s (rate random walk: +1/2); NaN when
  // fewer than two points lie there.
  double slope_short = 0.0;
  double slope_long = 0.0;

  /// The fitted Allan deviation at tau_s.
  double adev_at(double tau_s) const;
};

/// Fits N^2, B^2 and K^2 (all >= 0) to the curve by least squares on the
/// relative variance error, each point weighted by its cluster count (its
/// variance's relative uncertainty falls as 1/sqrt(clusters)).
NoiseFit fit_noise(const AllanCurve& curve);

/// 0.664 = sqrt(2 ln 2 / pi): the flat line of the Allan deviation over B.
constexpr double kFlickerFloor = 0.6642824702679523;

/// The white-noise level of a short window (engine running, vehicle at
/// rest): the sample standard deviation around the mean times sqrt(tau0),
/// in unit*sqrt(s). This is what a filter fed at that rate must assume, when
/// vibration raises the noise far above the sensor's own ARW or VRW.
double window_white_noise(const double* y, std::size_t n, double tau0_s);

}  // namespace navd::allan

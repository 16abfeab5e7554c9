// A long drive through the feeding loop with the covariance watched (issue
// 14, section 3): its symmetry, smallest eigenvalue and condition number once
// a second, and the NEES against the truth, for the soak test and
// scripts/soak.
#pragma once

#include <vector>

#include "tests/accuracy/drive.h"

namespace navd::test {

struct CovarianceFigures {
  std::size_t checks = 0;        // times the covariance was examined (once a second, aligned)
  std::size_t not_spd = 0;       // of them, not symmetric positive definite (Cholesky failed)
  double max_asymmetry = 0.0;    // max |P - P^T| / max |P|
  double min_eigenvalue = 1e300; // smallest eigenvalue seen (in the states' SI units squared)
  double max_condition = 0.0;    // largest eigenvalue ratio of P
  double max_condition_correlation = 0.0;  // the same of the correlation matrix (unit-free)
};

struct SoakHour {
  double mean_nees[3] = {};  // position, velocity, attitude
  double inside[3] = {};     // fraction of epochs inside the two-sided 95 % band of chi-square(3)
  double sigma_h_max_m = 0;  // largest horizontal position sigma
};

struct SoakResult {
  runtime::FeedResult run;
  CovarianceFigures P;
  std::vector<SoakHour> hours;  // per started hour of drive from from_s, its epochs
  SoakHour all;                 // over every evaluated epoch
  double band_lo = 0.0, band_hi = 0.0;
};

/// Runs cfg over the simulation, a solution each second evaluated from from_s on.
SoakResult soak(const sim::Simulation& sim, const NavdConfig& cfg, double from_s);

}  // namespace navd::test

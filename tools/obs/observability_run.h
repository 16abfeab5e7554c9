// `navtool obs` as a library call: the filter run over a recording with its
// linearization recorded (filter/observability.h), cut into windows (by time
// or by the motion), and per window the Gramians' singular values, rank,
// condition number, weakest directions and the covariance view.
//
// Coordinates: position, velocity and attitude error in NED at the first GPS
// fix (attitude: tilt_n, tilt_e, heading), the sensor errors as the filter
// has them; each state scaled by its prior one-sigma (filter/alignment.h
// prior_covariance, with the config's roll/pitch sigma), so that units do not
// decide the answer and the info form's eigenvalues are information relative
// to the prior's.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "config/config_loader.h"
#include "filter/observability.h"
#include "runtime/run_inputs.h"
#include "tools/obs/motion_windows.h"

namespace navd::obs {

struct ObsOptions {
  double from_s = -std::numeric_limits<double>::infinity();  // one window [from, to] when either is finite
  double to_s = std::numeric_limits<double>::infinity();
  double chunk_s = 1.0;    // the longest transition product; the windows' granularity
  double rel_tol = 1e-9;   // plain form's rank: singular values above rel_tol * its trace
  double info_tol = 1.0;   // info form's rank: information above this (1 = the prior's)
  MotionThresholds motion;
  // The magnetometer only for the alignment (a filter at rest needs it for
  // its heading), not fused after it: the run "without the magnetometer".
  bool mag_alignment_only = false;
};

struct WindowResult {
  std::string label;  // "static", "turning", ..., "from-to", "run"
  double t0_s = 0.0, t1_s = 0.0;
  int measurement_epochs = 0;
  GramianPair G;                      // referred to the state at the window's end
  GramianAnalysis plain, info;
  Eigen::VectorXd prior_ratio;        // the filter's posterior variance at the end over the prior, per state
  Eigen::VectorXd window_ratio;       // ... over its variance at the window's start
};

struct ObsResult {
  std::vector<std::string> names;  // per scaled state
  Eigen::VectorXd prior_sigma;     // the scaling, in the states' units
  std::vector<WindowResult> windows;  // the windows, then the whole run
  std::vector<GramianChunk> chunks;
  std::vector<Motion> chunk_motion;
};

/// Runs the filter of cfg over in and analyses it. Throws
/// std::invalid_argument when the filter never aligns (no Gramian), or for a
/// window with no chunk in it.
ObsResult run_observability(const NavdConfig& cfg, const MagneticReference* mag_ref, const runtime::RunInputs& in,
                            const ObsOptions& opt);

/// "0.71 bias_gz_radps + 0.70 heading": a unit direction by its components of
/// at least min_abs, largest first.
std::string direction_text(const Eigen::VectorXd& v, const std::vector<std::string>& names, double min_abs = 0.1);

}  // namespace navd::obs

// The error levels of the rough (consumer-MEMS, real-vehicle) effects of a
// scenario (docs/simulator.md, "Rough sensors"). Every level defaults to
// off, so a scenario without them (van, static, thermal) simulates exactly
// what it did before they existed.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>

#include "filter/filter_config.h"

namespace navd::sim {

// How an IMU sample relates to its time stamp is the filter's own
// SampleTiming (`imu.sample_timing`): the simulator writes what the filter reads.
const char* to_string(SampleTiming t);
/// "instant", "mean_before", "mean_after"; throws std::invalid_argument otherwise.
SampleTiming parse_sample_timing(const std::string& s);

/// The IMU's own part-level errors beyond equation 1 and its data stream.
struct MemsLevels {
  // Bias instability as flicker noise: the Allan deviation's flat part is
  // 0.664 x the scenario's *_bias_instability_* level (B), instead of a
  // Gauss-Markov process of that sigma.
  bool flicker_bias = false;
  double gyro_g_sensitivity_radps_per_mps2 = 0.0;  // sigma of each of the 9 terms
  double mount_sigma_rad = 0.0;                     // sigma of each IMU-to-vehicle angle
  double time_offset_max_s = 0.0;                   // offset drawn uniformly in [-max, max]
  double jitter_s = 0.0;                            // sigma of the time-stamp jitter
  double drop_probability = 0.0;                    // of each sample
  bool increments = false;                          // delta-angle/velocity instead of rates
  SampleTiming timing = SampleTiming::Instant;
};

/// Vibration of the vehicle body at the IMU: engine harmonics (running also at
/// rest) and broadband road noise growing with speed. Levels are the white
/// noise of the same per-sample RMS at the IMU's rate (what a static window
/// with the engine running shows).
struct VibrationLevels {
  std::array<double, 2> engine_hz{0.0, 0.0};  // fundamental drawn in [lo, hi]; harmonics 1 and 2
  double engine_gyro_rad_per_sqrts = 0.0;
  double engine_accel_mps_per_sqrts = 0.0;
  double road_gyro_rad_per_sqrts = 0.0;   // at road_ref_speed_mps, proportional to speed
  double road_accel_mps_per_sqrts = 0.0;
  double road_ref_speed_mps = 10.0;
  bool any() const {
    return engine_gyro_rad_per_sqrts > 0.0 || engine_accel_mps_per_sqrts > 0.0 ||
           road_gyro_rad_per_sqrts > 0.0 || road_accel_mps_per_sqrts > 0.0;
  }
};

/// The vehicle's own motion beyond the path: sideslip and suspension angles
/// proportional to the lateral and longitudinal accelerations.
struct VehicleLevels {
  double sideslip_rad_per_mps2 = 0.0;  // velocity right of the nose per m/s^2 to the right
  double roll_rad_per_mps2 = 0.0;      // body rolls out of the turn (left-down in a right turn)
  double pitch_rad_per_mps2 = 0.0;     // nose down when braking, up when accelerating
  bool any() const {
    return sideslip_rad_per_mps2 != 0.0 || roll_rad_per_mps2 != 0.0 || pitch_rad_per_mps2 != 0.0;
  }
};

/// A real receiver: overconfident sigmas, RTK fixed/float/single switching,
/// multipath jumps, random outages, a rate of 4 or 5 Hz.
struct ReceiverLevels {
  std::array<double, 2> rate_choices_hz{0.0, 0.0};  // one drawn per seed (0: gps.rate_hz)
  bool fix_switching = false;
  // Per fix state, in the order RTK fixed, RTK float, single:
  std::array<double, 3> mean_duration_s{180.0, 20.0, 10.0};
  std::array<double, 3> sigma_horizontal_m{0.025, 0.3, 1.5};     // true error (vertical: x2)
  std::array<double, 3> reported_horizontal_m{0.01, 0.1, 0.8};   // what the receiver reports
  double sigma_spread = 0.0;  // the true sigmas scaled per seed by U(1 - spread, 1 + spread)
  double reported_velocity_mps = 0.0;  // 0: the true velocity sigma is reported
  double multipath_per_h = 0.0;
  std::array<double, 2> multipath_m{0.2, 3.0};  // jump size, log-uniform
  std::array<double, 2> multipath_s{2.0, 10.0};
  double outages_per_h = 0.0;
  std::array<double, 2> outage_s{5.0, 30.0};
  bool any() const {
    return rate_choices_hz[0] > 0.0 || fix_switching || sigma_spread > 0.0 ||
           reported_velocity_mps > 0.0 || multipath_per_h > 0.0 || outages_per_h > 0.0;
  }
};

/// The navd.toml a user would write from the datasheet and an Allan plot
/// (scenario table [config]); when absent the generated config matches the
/// simulated sensors.
struct UserConfigLevels {
  bool present = false;
  double gyro_arw_rad_per_sqrts = 0.0;
  double accel_vrw_mps_per_sqrts = 0.0;
  double gyro_bias_sigma_radps = 0.0;
  double accel_bias_sigma_mps2 = 0.0;
  double gyro_bias_process = 0.0;   // random walk, rad/s/sqrt(s)
  double accel_bias_process = 0.0;  // random walk, m/s^2/sqrt(s)
  double scale_sigma = 0.0;         // accelerometer and gyro scale states (0: off)
  double misalign_sigma = 0.0;      // non-orthogonality and misalignment states (0: off)
  double lever_arm_error_m = 0.0;   // the config's lever arm off by U(0, this) in a random direction
  // What the user believes of the unknowns (0: the state off): the lever
  // arm's sigma (m), the time offset's (s) and the mounting's (rad).
  double lever_arm_sigma_m = 0.0;
  double time_offset_sigma_s = 0.0;
  double mount_sigma_rad = 0.0;
};

}  // namespace navd::sim

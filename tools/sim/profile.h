// Smooth scalar motion profiles: a channel (speed, yaw, ...) is piecewise, and
// in each piece moves from its start value by `delta` with a rate that rises
// from zero with a septic smoothstep over `ramp_s`, holds, and falls back to
// zero over the last `ramp_s` (a smoothed trapezoid). Value and rate are
// closed-form; the rate has continuous derivatives up to the third order, so
// a speed channel gives continuous jerk and an angle channel a C^3 rate.
#pragma once

namespace navd::sim {

/// s(x) = 35x^4 - 84x^5 + 70x^6 - 20x^7 on [0, 1]: 0 -> 1 with its first
/// three derivatives zero at both ends (septic smoothstep).
double smoothstep7(double x);

/// Integral of smoothstep7 from 0 to x.
double smoothstep7_integral(double x);

/// Derivative of smoothstep7: 140 x^3 (1 - x)^3.
double smoothstep7_derivative(double x);

/// Value and first and second time derivatives of a channel.
struct ProfileValue {
  double value = 0.0;
  double rate = 0.0;
  double accel = 0.0;
};

/// One piece of a channel over [0, duration_s] (local time).
struct ProfilePiece {
  double start = 0.0;   // value at the start of the piece
  double delta = 0.0;   // change over the piece
  double ramp_s = 0.0;  // rise/fall time of the rate, 0 < ramp_s <= duration_s / 2
  double duration_s = 0.0;

  /// Value, rate and its derivative at local time tau in [0, duration_s] (clamped).
  ProfileValue at(double tau) const;
};

}  // namespace navd::sim

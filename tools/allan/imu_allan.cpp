#include "tools/allan/imu_allan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/time.h"
#include "core/units.h"

namespace navd::allan {
namespace {

constexpr const char* kAxisNames[6] = {"gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"};

// Conversions from SI to the units of the [imu] keys.
double white_unit(int axis, double v) { return axis < 3 ? v * kRadToDeg * 60.0 : v * 60.0; }
double bias_unit(int axis, double v) { return axis < 3 ? v * kRadToDeg * 3600.0 : v / kMilliG_mps2; }
// Rate random walk: deg/h/sqrt(h) and mg/sqrt(h).
double rrw_unit(int axis, double v) {
  return axis < 3 ? v * kRadToDeg * 3600.0 * 60.0 : v / kMilliG_mps2 * 60.0;
}

// The axis of sensor `first` (0 gyros, 3 accelerometers) where get() is largest.
template <class Get>
const AxisAllan& largest(const ImuAllan& a, int first, Get get) {
  int best = first;
  for (int i = first + 1; i < first + 3; ++i)
    if (get(a.axes[i]) > get(a.axes[best])) best = i;
  return a.axes[best];
}

}  // namespace

ImuAllan analyse_imu(const std::vector<ImuSample>& samples, const WindowSpec& window) {
  const std::size_t n = samples.size();
  if (n < 64) throw std::invalid_argument("Allan analysis: fewer than 64 IMU samples");
  std::vector<double> dt(n - 1);
  for (std::size_t k = 1; k < n; ++k) dt[k - 1] = ns_to_s(samples[k].t_ns - samples[k - 1].t_ns);
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  ImuAllan a;
  a.tau0_s = sorted[sorted.size() / 2];
  a.samples = n;
  a.duration_s = ns_to_s(samples.back().t_ns - samples.front().t_ns);

  // Window: the samples with start <= t - t0 < start + length.
  std::size_t w0 = 0, w1 = 0;
  if (window.length_s > 0.0) {
    const std::int64_t t0 = samples.front().t_ns + s_to_ns(window.start_s);
    const std::int64_t t1 = t0 + s_to_ns(window.length_s);
    while (w0 < n && samples[w0].t_ns < t0) ++w0;
    w1 = w0;
    while (w1 < n && samples[w1].t_ns < t1) ++w1;
    if (w1 - w0 < 2) throw std::invalid_argument("Allan analysis: the --window-s window holds fewer than 2 samples");
    a.window_start_s = window.start_s;
    a.window_s = window.length_s;
  }

  std::vector<double> y(n);
  for (int axis = 0; axis < 6; ++axis) {
    for (std::size_t k = 0; k < n; ++k) {
      const ImuSample& s = samples[k];
      const double v = axis < 3 ? s.w_ib_b_radps(axis) : s.f_b_mps2(axis - 3);
      // An increment is the mean rate over the interval times that interval.
      y[k] = s.increments ? v / (k > 0 ? dt[k - 1] : a.tau0_s) : v;
    }
    AxisAllan& ax = a.axes[axis];
    ax.name = kAxisNames[axis];
    ax.curve = overlapping_adev(y, a.tau0_s);
    ax.fit = fit_noise(ax.curve);
    if (w1 > w0) ax.window_white = window_white_noise(y.data() + w0, w1 - w0, a.tau0_s);
  }
  return a;
}

std::string report_text(const ImuAllan& a) {
  std::string out;
  char line[400];
  std::snprintf(line, sizeof line,
                "%zu samples over %.1f s, tau0 %.6f s (%.1f Hz); %zu cluster times %.4g to %.4g s\n",
                a.samples, a.duration_s, a.tau0_s, 1.0 / a.tau0_s, a.axes[0].curve.tau_s.size(),
                a.axes[0].curve.tau_s.front(), a.axes[0].curve.tau_s.back());
  out += line;
  out += "axis      white noise            bias instability   rate random walk        "
         "slope(tau<=1s) slope(tau>tau_min) tau_min_s  min/0.664";
  if (a.window_s > 0.0) out += "  window white noise";
  out += "\n";
  for (int i = 0; i < 6; ++i) {
    const AxisAllan& ax = a.axes[i];
    const NoiseFit& f = ax.fit;
    const char* wu = i < 3 ? "deg/sqrt(h)" : "m/s/sqrt(h)";
    const char* bu = i < 3 ? "deg/h" : "mg";
    const char* ku = i < 3 ? "deg/h/sqrt(h)" : "mg/sqrt(h)";
    std::snprintf(line, sizeof line, "%-8s  %10.4g %-11s %10.4g %-6s  %10.4g %-13s %+14.3f %+18.3f %9.4g %10.4g",
                  ax.name.c_str(), white_unit(i, f.white), wu, bias_unit(i, f.bias_instability), bu,
                  rrw_unit(i, f.rate_random_walk), ku, f.slope_short, f.slope_long, f.tau_min_s,
                  bias_unit(i, f.adev_min / kFlickerFloor));
    out += line;
    if (ax.window_white) {
      std::snprintf(line, sizeof line, "  %10.4g %s", white_unit(i, *ax.window_white), wu);
      out += line;
    }
    out += "\n";
  }
  if (a.window_s > 0.0) {
    std::snprintf(line, sizeof line,
                  "window: %.1f s from %.1f s after the first sample (std x sqrt(tau0))\n",
                  a.window_s, a.window_start_s);
    out += line;
  }
  return out;
}

std::string imu_keys_toml(const ImuAllan& a) {
  const bool window = a.window_s > 0.0;
  const auto white = [window](const AxisAllan& x) {
    return window ? *x.window_white : x.fit.white;
  };
  const auto bias = [](const AxisAllan& x) { return x.fit.bias_instability; };
  char buf[1200];
  std::snprintf(
      buf, sizeof buf,
      "# navtool allan: the largest axis of each sensor; white noise from %s\n"
      "[imu]\n"
      "rate_hz = %.6g\n"
      "gyro_arw_deg_per_sqrt_h = %.4g\n"
      "accel_vrw_mps_per_sqrt_h = %.4g\n"
      "bias_process = \"gauss_markov\"\n"
      "bias_tau_s = %.4g  # the flat part of that gyro's Allan curve\n"
      "gyro_bias_process_deg_per_h = %.4g  # bias instability as the steady-state sigma\n"
      "accel_bias_process_mg = %.4g\n",
      window ? "the static window (--window-s)" : "the Allan fit", 1.0 / a.tau0_s,
      white_unit(0, white(largest(a, 0, white))), white_unit(3, white(largest(a, 3, white))),
      largest(a, 0, bias).fit.tau_min_s, bias_unit(0, bias(largest(a, 0, bias))),
      bias_unit(3, bias(largest(a, 3, bias))));
  return buf;
}

}  // namespace navd::allan

#include "tools/post/runner.h"

#include <array>
#include <cmath>
#include <sstream>

namespace navd::post {

RunResult run_navigator(const NavdConfig& cfg, const MagneticReference* mag_ref, const RunInputs& in,
                        const RunOptions& opt, const RunSinks& sinks) {
  const FilterConfig& fc = cfg.filter;
  Navigator nav(fc, mag_ref);
  RunResult res;
  const bool compensate = !fc.states.accel_temp && fc.imu.thermal.order > 0;
  const std::int64_t until_ns =
      std::isfinite(opt.until_s) ? s_to_ns(opt.until_s) : std::numeric_limits<std::int64_t>::max();
  const std::int64_t out_period_ns = s_to_ns(1.0 / fc.filter.output_rate_hz);
  const std::int64_t half_imu_ns = s_to_ns(0.5 / fc.imu.rate_hz);
  std::int64_t next_out_ns = std::numeric_limits<std::int64_t>::min();
  std::size_t ig = 0, im = 0;
  std::array<UpdateRecord, 64> recs;
  const std::size_t n = in.imu.size();
  const std::size_t step = std::max<std::size_t>(1, n / 100);
  Solution sol;

  for (std::size_t i = 0; i < n; ++i) {
    ImuSample s = in.imu[i];
    if (s.t_ns > until_ns) break;
    while (ig < in.gps.size() && in.gps[ig].t_rx_ns <= s.t_ns) nav.push_gps(in.gps[ig++]);
    while (im < in.mag.size() && in.mag[im].t_ns <= s.t_ns) nav.push_mag(in.mag[im++]);
    if (compensate && s.has_temperature) {
      const double dt = i > 0 ? ns_to_s(s.t_ns - in.imu[i - 1].t_ns) : 1.0 / fc.imu.rate_hz;
      compensate_thermal(s, fc.imu.thermal, dt);
      ++res.thermal_compensated;
    }
    nav.push_imu(s);
    if (sinks.update)
      for (int k; (k = nav.drain_updates(recs.data(), static_cast<int>(recs.size()))) > 0;)
        for (int j = 0; j < k; ++j) sinks.update(recs[j]);
    if (nav.solution(sol)) {
      if (std::isnan(res.aligned_at_s)) res.aligned_at_s = ns_to_s(sol.t_ns);
      // Output on the grid of the output period, to the nearest IMU sample.
      if (next_out_ns == std::numeric_limits<std::int64_t>::min())
        next_out_ns = (sol.t_ns / out_period_ns) * out_period_ns;
      if (sol.t_ns + half_imu_ns >= next_out_ns) {
        if (sinks.solution) sinks.solution(sol);
        ++res.solutions;
        while (next_out_ns <= sol.t_ns + half_imu_ns) next_out_ns += out_period_ns;
      }
    }
    if (opt.progress && i % step == 0) opt.progress(static_cast<double>(i) / n);
  }
  if (opt.progress) opt.progress(1.0);
  res.counters = nav.counters();
  return res;
}

std::string run_summary(const RunResult& r) {
  const NavCounters& c = r.counters;
  std::ostringstream o;
  o << "solutions: " << r.solutions;
  if (!std::isnan(r.aligned_at_s)) o << " (aligned at t = " << r.aligned_at_s << " s)";
  else o << " (never aligned: no GPS fix, or no static/moving period to align in)";
  o << "\nimu: " << c.imu_samples << " samples, " << c.imu_rejected << " rejected, " << c.imu_gaps << " gaps";
  if (r.thermal_compensated) o << ", " << r.thermal_compensated << " thermally compensated";
  o << "\ngps: " << c.gps_received << " received, " << c.gps_invalid << " invalid, " << c.gps_late << " late, "
    << c.gps_dropped << " dropped, " << c.gps_resets << " resets";
  o << "\nmag: " << c.mag_received << " received, " << c.mag_invalid << " invalid, " << c.mag_late << " late, "
    << c.mag_gate_magnitude << " magnitude-gated, " << c.mag_gate_dip << " dip-gated";
  o << "\nupdates: " << c.updates << " epochs, " << c.iterations << " iterations, " << c.numerical_faults
    << " numerical faults";
  for (int t = 0; t < kMeasTypeCount; ++t)
    if (c.fused[t] || c.rejected[t])
      o << "\n  " << meas_type_name(static_cast<MeasType>(t)) << ": " << c.fused[t] << " fused, " << c.rejected[t]
        << " rejected";
  return o.str();
}

}  // namespace navd::post

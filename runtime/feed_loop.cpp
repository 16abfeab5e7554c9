#include "runtime/feed_loop.h"

#include <array>
#include <cmath>
#include <sstream>

#include "config/thermal_rule.h"

namespace navd::runtime {

FeedLoop::FeedLoop(const NavdConfig& cfg, const MagneticReference* mag_ref, bool imu_compensated,
                   FeedSinks sinks)
    : nav_(cfg.filter, mag_ref),
      sinks_(std::move(sinks)),
      thermal_(cfg.filter.imu.thermal),
      compensate_(!imu_compensated && thermal_stage(cfg.filter) == ThermalStage::Samples &&
                  cfg.filter.imu.thermal.order > 0),
      nominal_dt_s_(1.0 / cfg.filter.imu.rate_hz),
      out_period_ns_(s_to_ns(1.0 / cfg.filter.filter.output_rate_hz)),
      half_imu_ns_(s_to_ns(0.5 / cfg.filter.imu.rate_hz)) {
  nav_.set_observer(sinks_.observer);
}

void FeedLoop::imu(const ImuSample& raw) {
  ImuSample s = raw;
  if (compensate_ && s.has_temperature) {
    const double dt = prev_imu_ns_ != std::numeric_limits<std::int64_t>::min() ? ns_to_s(s.t_ns - prev_imu_ns_)
                                                                               : nominal_dt_s_;
    compensate_thermal(s, thermal_, dt);
    ++res_.thermal_compensated;
  }
  prev_imu_ns_ = s.t_ns;
  nav_.push_imu(s);
  if (sinks_.update) {
    std::array<UpdateRecord, 64> recs;
    for (int k; (k = nav_.drain_updates(recs.data(), static_cast<int>(recs.size()))) > 0;)
      for (int j = 0; j < k; ++j) sinks_.update(recs[j]);
  }
  if (!nav_.aligned()) return;
  const std::int64_t t = nav_.output_t_ns();
  if (std::isnan(res_.aligned_at_s)) res_.aligned_at_s = ns_to_s(t);
  if (next_out_ns_ == std::numeric_limits<std::int64_t>::min()) next_out_ns_ = (t / out_period_ns_) * out_period_ns_;
  if (t + half_imu_ns_ < next_out_ns_) return;
  nav_.solution(sol_);
  if (sinks_.solution) sinks_.solution(sol_);
  ++res_.solutions;
  while (next_out_ns_ <= t + half_imu_ns_) next_out_ns_ += out_period_ns_;
}

FeedResult FeedLoop::result() const {
  FeedResult r = res_;
  r.counters = nav_.counters();
  return r;
}

std::string run_summary(const FeedResult& r) {
  const NavCounters& c = r.counters;
  std::ostringstream o;
  o << "solutions: " << r.solutions;
  if (!std::isnan(r.aligned_at_s)) o << " (aligned at t = " << r.aligned_at_s << " s)";
  else o << " (never aligned: no GPS fix, or no static/moving period to align in)";
  o << "\nimu: " << c.imu_samples << " samples, " << c.imu_rejected << " rejected, " << c.imu_gaps << " gaps";
  if (c.imu_coasted) o << " (" << c.imu_coasted << " coasted over)";
  if (c.imu_temp_invalid) o << ", " << c.imu_temp_invalid << " with an invalid temperature (left out)";
  if (c.imu_saturated) o << ", " << c.imu_saturated << " saturated (left out)";
  if (c.imu_stale) o << ", " << c.imu_stale << " after lost data";
  if (c.imu_overflow) o << ", " << c.imu_overflow << " processed early (delay line full)";
  if (r.thermal_compensated) o << ", " << r.thermal_compensated << " thermally compensated";
  o << "\ngps: " << c.gps_received << " received, " << c.gps_invalid << " invalid, " << c.gps_late << " late, "
    << c.gps_dropped << " dropped, " << c.gps_resets << " resets";
  if (c.gps_inflations) o << ", " << c.gps_inflations << " covariance inflations after rejections";
  if (c.gps_sigma_scale != 1.0) o << ", receiver sigmas scaled by " << c.gps_sigma_scale;
  if (c.gps_velocity_sigma_scale != 1.0) o << ", velocity sigmas by " << c.gps_velocity_sigma_scale;
  if (c.imu_noise_scale != 1.0) o << ", IMU white noise by " << c.imu_noise_scale;
  if (c.gps_stale) o << ", " << c.gps_stale << " after lost data";
  o << "\nmag: " << c.mag_received << " received, " << c.mag_invalid << " invalid, " << c.mag_late << " late, "
    << c.mag_gate_magnitude << " magnitude-gated, " << c.mag_gate_dip << " dip-gated";
  if (c.mag_dropped) o << ", " << c.mag_dropped << " dropped";
  if (c.mag_saturated) o << ", " << c.mag_saturated << " saturated (not fused)";
  if (c.mag_stale) o << ", " << c.mag_stale << " after lost data";
  o << "\nupdates: " << c.updates << " epochs, " << c.iterations << " iterations, " << c.numerical_faults
    << " numerical faults";
  for (int t = 0; t < kMeasTypeCount; ++t)
    if (c.fused[t] || c.rejected[t])
      o << "\n  " << meas_type_name(static_cast<MeasType>(t)) << ": " << c.fused[t] << " fused, " << c.rejected[t]
        << " rejected";
  return o.str();
}

}  // namespace navd::runtime

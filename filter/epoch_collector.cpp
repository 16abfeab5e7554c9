#include "filter/epoch_collector.h"

#include <algorithm>
#include <cmath>

#include "filter/chi_square.h"
#include "filter/earth.h"
#include "filter/gps_consistency.h"
#include "filter/magnetic_field.h"

namespace navd {
namespace {

// The field changes by a few nT per km: re-evaluating the model every 100 m
// keeps it well inside the measurement noise at a fraction of the cost.
constexpr double kFieldCacheRadius_m = 100.0;

// The GPS velocity's lever-arm term C (w x l) and its acceleration a_e take
// the IMU's motion over this window, centred on the epoch, not one sample:
// a sample's rate carries the engine's vibration (about 1 deg/s RMS per
// sample on a car at 100 Hz, above the body's roll and pitch rates), and a
// regressor that noisy makes the lever-arm state's least squares shrink it
// towards zero with a collapsing sigma (errors in variables: seen on the
// rough car, its vertical lever arm of -0.9 m estimated at -0.1 m with 1 cm
// sigma). 0.1 s nulls vibration at multiples of 10 Hz and keeps the
// vehicle's own motion, which is slower; a receiver's velocity is itself
// smoothed over its tracking loops' time constant.
constexpr double kMotionWindow_s = 0.1;

// The NIS above which a GPS fix of this dimension is down-weighted; 0: never.
double huber_nis(const GpsConfig& c, int dim) {
  return c.huber_probability > 0.0 ? chi_square_quantile(c.huber_probability, dim) : 0.0;
}

}  // namespace

EpochCollector::EpochCollector(const FilterConfig& cfg, const StateLayout& L, const ImuCorrector& imu,
                               const MagneticReference* mag_ref)
    : cfg_(cfg),
      L_(L),
      imu_(imu),
      mag_ref_(mag_ref),
      half_period_ns_(s_to_ns(0.5 / cfg.imu.rate_hz)),
      mag_cal_(mag_calibration_matrix(cfg.mag)),
      gps_pos_(L_),
      gps_vel_(L_, imu_),
      mag_vec_(L_),
      mag_head_(L_),
      zupt_(L_),
      zaru_(L_, imu_),
      nhc_(L_, cfg.imu.C_b_v),
      temp_(L_),
      gate_gps_pos_(chi_square_quantile(cfg.gps.gate_probability, 3)),
      gate_gps_vel_(chi_square_quantile(cfg.gps.gate_probability, 3)),
      gate_gps_vel_h_(chi_square_quantile(cfg.gps.gate_probability, 2)),
      gate_mag_vec_(chi_square_quantile(cfg.mag.gate_probability, 3)),
      gate_mag_head_(chi_square_quantile(cfg.mag.gate_probability, 1)),
      gate_nhc_(chi_square_quantile(cfg.constraints.nhc_gate_probability, 2)),
      gate_zupt_(chi_square_quantile(cfg.constraints.zupt_gate_probability, 3)),
      huber_gps_pos_(huber_nis(cfg.gps, 3)),
      huber_gps_vel_(huber_nis(cfg.gps, 3)),
      huber_gps_vel_h_(huber_nis(cfg.gps, 2)),
      past_(static_cast<std::size_t>(std::ceil(0.5 * kMotionWindow_s * cfg.imu.rate_hz)) + 1) {}

ImuSample EpochCollector::centred_mean(const ImuSample& s, const DelayLine& delay) const {
  const double period_s = 1.0 / cfg_.imu.rate_hz;
  const std::int64_t half_ns = s_to_ns(0.5 * kMotionWindow_s);
  ImuSample m = as_rate(s, period_s);
  m.w_ib_b_radps.setZero();
  m.f_b_mps2.setZero();
  int n = 0;
  const auto add = [&](const ImuSample& r) {
    m.w_ib_b_radps += r.w_ib_b_radps;
    m.f_b_mps2 += r.f_b_mps2;
    ++n;
  };
  for (std::size_t i = 0; i < past_.size(); ++i)
    if (past_[i].t_ns >= s.t_ns - half_ns) add(as_rate(past_[i], period_s));
  for (std::size_t i = 0; i < delay.imu.size() && delay.imu[i].t_ns <= s.t_ns + half_ns; ++i)
    add(as_rate(delay.imu[i], period_s));
  m.w_ib_b_radps /= n;
  m.f_b_mps2 /= n;
  return m;
}

int EpochCollector::collect(const ImuSample& s, const Context& ctx, const MeasurementModel** models, double* gates) {
  past_.push(s);
  int k = collect_gps(s, ctx, models, gates);
  k += collect_mag(s, ctx, models + k, gates + k);
  k += collect_constraints(s, ctx, models + k, gates + k);
  return k;
}

Eigen::Vector3d EpochCollector::calibrated_mag_b(const MagSample& m) const {
  return mag_cal_ * (m.B_m_nT - cfg_.mag.hard_iron_nT);
}

const Eigen::Vector3d& EpochCollector::reference_field_e(const Eigen::Vector3d& r_e_m, Eigen::Vector3d& B_ref_n) {
  if ((r_e_m - ref_r_e_m_).squaredNorm() > kFieldCacheRadius_m * kFieldCacheRadius_m) {
    const Geodetic g = earth::ecef_to_geodetic(r_e_m);
    ref_B_n_ = mag_ref_->field_n_nT(g, cfg_.decimal_year);
    ref_B_e_ = earth::C_n_e(g.lat_rad, g.lon_rad) * ref_B_n_;
    ref_r_e_m_ = r_e_m;
  }
  B_ref_n = ref_B_n_;
  return ref_B_e_;
}

int EpochCollector::collect_gps(const ImuSample& s, const Context& ctx, const MeasurementModel** models, double* gates) {
  gps_in_epoch_ = false;
  // A fix is fused at the epoch of its time of validity on the IMU clock,
  // its stamp plus the time offset, so that the model carries it over at
  // most half a period: carried over the whole offset (0.2 s on a rough
  // car), the velocity's arc in a turn and the lever arm's rotation are
  // centimetres, and the time-offset state learnt them, pulled towards 0.
  // A fix whose validity is already behind the horizon (an offset more
  // negative than the horizon allows for) is fused at once, carried over the
  // difference, unless its stamp is behind too.
  const std::int64_t offset_ns = s_to_ns(ctx.x.gps_time_offset_s);
  while (!ctx.delay.gps.empty() && ctx.delay.gps.front().t_ns + offset_ns <= s.t_ns + half_period_ns_) {
    // Late: it was due at an epoch already processed. A fix between two
    // samples further apart than a period (a missing sample, a halved
    // rate) is this epoch's, carried over its dt.
    const std::int64_t t_ns = ctx.delay.gps.front().t_ns;
    if (std::max(t_ns, t_ns + offset_ns) < ctx.previous_t_ns + half_period_ns_) {
      ++ctx.counters.gps_late;
    } else {
      if (gps_in_epoch_) ++ctx.counters.gps_late;  // superseded by a newer fix in the same epoch
      epoch_gps_ = ctx.delay.gps.front();
      gps_in_epoch_ = true;
    }
    ctx.delay.gps.pop();
  }
  if (!gps_in_epoch_) return 0;
  const GpsSample& g = epoch_gps_;
  if (g.has_velocity) ctx.statics.set_gps_speed(g.v_n_mps.norm(), g.sigma_v_mps, g.t_ns + offset_ns);
  const Eigen::Matrix3d C_n_e = earth::C_n_e(g.lat_rad, g.lon_rad);
  const double dt = ns_to_s(g.t_ns - s.t_ns);
  // The acceleration carries the velocity to the time of validity.
  const ImuSample rate = centred_mean(s, ctx.delay);
  Eigen::Vector3d w, f;
  imu_.correct(ctx.x, rate, 0.0, w, f);
  const Eigen::Vector3d a_e = ctx.x.nav.q_b_e * f + ctx.gravity.at(ctx.x.nav.r_e_m) -
                              2.0 * earth::omega_ie_e().cross(ctx.x.nav.v_e_mps);
  const Eigen::Vector3d sig = g.sigma_r_n_m.cwiseMax(gps_sigma_floor_m(cfg_.gps, g.fix));
  gps_pos_.set(earth::geodetic_to_ecef({g.lat_rad, g.lon_rad, g.h_m}),
               gps_variance_scale_ * (C_n_e * sig.cwiseAbs2().asDiagonal() * C_n_e.transpose()), dt);
  int k = 0;
  gps_pos_.set_huber_nis(huber_gps_pos_);
  models[k] = &gps_pos_;
  gates[k++] = gate_gps_pos_;
  if (cfg_.gps.fuse_velocity && g.has_velocity) {
    gps_vel_.set(C_n_e * g.v_n_mps,
                 gps_velocity_variance_scale_ * g.sigma_v_mps * g.sigma_v_mps * Eigen::Matrix3d::Identity(), dt,
                 rate, a_e);
    if (!g.has_vertical_velocity) gps_vel_.set_horizontal_only(C_n_e);
    gps_vel_.set_huber_nis(g.has_vertical_velocity ? huber_gps_vel_ : huber_gps_vel_h_);
    models[k] = &gps_vel_;
    gates[k++] = g.has_vertical_velocity ? gate_gps_vel_ : gate_gps_vel_h_;
  }
  return k;
}

int EpochCollector::collect_mag(const ImuSample& s, const Context& ctx, const MeasurementModel** models, double* gates) {
  bool have = false;
  MagSample m;
  while (!ctx.delay.mag.empty() && ctx.delay.mag.front().t_ns <= s.t_ns + half_period_ns_) {
    m = ctx.delay.mag.front();
    have = true;
    ctx.delay.mag.pop();
  }
  if (!have || cfg_.mag.mode == MagMode::Off) return 0;
  if (last_mag_fused_ns_ != INT64_MIN &&
      s.t_ns - last_mag_fused_ns_ < s_to_ns(1.0 / cfg_.mag.fuse_rate_hz) - half_period_ns_)
    return 0;
  const Eigen::Vector3d B_b = calibrated_mag_b(m);
  Eigen::Vector3d B_ref_n;
  const Eigen::Vector3d B_ref_e = reference_field_e(ctx.x.nav.r_e_m, B_ref_n);
  const Geodetic g = earth::ecef_to_geodetic(ctx.x.nav.r_e_m);
  const Eigen::Matrix3d C_b_n = earth::C_n_e(g.lat_rad, g.lon_rad).transpose() * ctx.x.nav.q_b_e.toRotationMatrix();
  switch (mag_gate(B_b - ctx.x.mag_bias_b_nT, C_b_n, B_ref_n, cfg_.mag.magnitude_gate_nT, cfg_.mag.dip_gate_rad)) {
    case MagGate::Magnitude: ++ctx.counters.mag_gate_magnitude; return 0;
    case MagGate::Dip: ++ctx.counters.mag_gate_dip; return 0;
    case MagGate::Pass: break;
  }
  last_mag_fused_ns_ = s.t_ns;
  if (cfg_.mag.mode == MagMode::Vector) {
    mag_vec_.set(B_b, B_ref_e, cfg_.mag.sigma_nT);
    models[0] = &mag_vec_;
    gates[0] = gate_mag_vec_;
  } else {
    mag_head_.set(B_b, B_ref_n, cfg_.mag.heading_sigma_rad);
    models[0] = &mag_head_;
    gates[0] = gate_mag_head_;
  }
  return 1;
}

int EpochCollector::collect_constraints(const ImuSample& s, const Context& ctx, const MeasurementModel** models, double* gates) {
  const ConstraintConfig& c = cfg_.constraints;
  if (last_constraint_ns_ != INT64_MIN && s.t_ns - last_constraint_ns_ < s_to_ns(1.0 / c.nhc_rate_hz) - half_period_ns_)
    return 0;
  last_constraint_ns_ = s.t_ns;
  int k = 0;
  // Without GPS the IMU cannot tell rest from a smooth constant-speed run,
  // nor, for a moment, from a smooth start; the filter's own speed, which
  // integrates the start's acceleration at once, can, within its uncertainty.
  const double sigma_v = std::sqrt(ctx.P.block<3, 3>(L_.at(Block::Vel), L_.at(Block::Vel)).trace() / 3.0);
  if (ctx.statics.is_static(s.t_ns) && ctx.x.nav.v_e_mps.norm() < c.static_max_speed_mps + 3.0 * sigma_v) {
    if (c.zupt) {
      zupt_.set(c.zupt_sigma_mps);
      models[k] = &zupt_;
      gates[k++] = gate_zupt_;
    }
    if (c.zaru) {
      // The window mean still carries the angle random walk of its samples.
      const double arw = cfg_.imu.gyro_arw_rad_per_sqrts;
      const double sigma = std::sqrt(c.zaru_sigma_radps * c.zaru_sigma_radps + arw * arw / c.static_window_s);
      zaru_.set(ctx.statics.mean_w(), sigma);
      models[k] = &zaru_;
      gates[k++] = gate_zupt_;
    }
  } else if (c.nhc && ctx.x.nav.v_e_mps.norm() > c.nhc_min_speed_mps) {
    nhc_.set(c.nhc_sigma_mps);
    models[k] = &nhc_;
    gates[k++] = gate_nhc_;
  }
  if (L_.has(Block::AccelTemp) && s.has_temperature) {
    temp_.set(s.temp_a_C, cfg_.imu.temp_sensor_sigma_C);
    models[k] = &temp_;
    gates[k++] = 0.0;
  }
  return k;
}

}  // namespace navd

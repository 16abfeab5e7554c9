#include "filter/navigator.h"

#include <stdexcept>
#include <string>

#include "filter/chi_square.h"
#include "filter/earth.h"
#include "filter/magnetic_field.h"
#include "filter/rotation.h"

namespace navd {
namespace {

void require(bool ok, const char* key, const char* why) {
  if (!ok) throw std::invalid_argument(std::string(key) + ": " + why);
}

const FilterConfig& validated(const FilterConfig& c) {
  require(c.imu.rate_hz > 0.0, "imu.rate_hz", "must be positive");
  require(c.imu.accel_vrw_mps_per_sqrts > 0.0, "imu.accel_vrw_mps_per_sqrt_h", "must be positive");
  require(c.imu.gyro_arw_rad_per_sqrts > 0.0, "imu.gyro_arw_deg_per_sqrt_h", "must be positive");
  require(c.imu.bias_tau_s > 0.0, "imu.bias_tau_s", "must be positive");
  require(c.imu.thermal.order >= 0 && c.imu.thermal.order <= ThermalModel::kMaxOrder, "imu.thermal.accel_coeff_mps2",
          "polynomial order must be 0 to 3");
  require(!c.states.accel_temp || c.imu.thermal.order > 0, "states.accel_temp",
          "the temperature states need a thermal model ([imu.thermal] accel_coeff_mps2)");
  require(c.imu.temp_sensor_sigma_C > 0.0, "imu.temp_sensor_sigma_C", "must be positive");
  require(c.filter.delay_horizon_s >= 0.0 && c.filter.delay_horizon_s <= 5.0, "filter.delay_horizon_s",
          "must be between 0 and 5 s");
  require(c.filter.output_rate_hz > 0.0, "output.rate_hz", "must be positive");
  require(c.gps.gate_probability > 0.0 && c.gps.gate_probability < 1.0, "gps.gate_probability",
          "must be between 0 and 1");
  require(c.mag.gate_probability > 0.0 && c.mag.gate_probability < 1.0, "mag.gate_probability",
          "must be between 0 and 1");
  require(c.mag.sigma_nT > 0.0, "mag.sigma_nT", "must be positive");
  require(c.mag.heading_sigma_rad > 0.0, "mag.heading_sigma_deg", "must be positive");
  require(c.mag.fuse_rate_hz > 0.0, "mag.fuse_rate_hz", "must be positive");
  require(std::fabs(c.mag.soft_iron.determinant()) > 1e-6, "mag.soft_iron", "must be invertible");
  require(c.constraints.nhc_rate_hz > 0.0, "constraints.nhc_rate_hz", "must be positive");
  require(c.constraints.zupt_sigma_mps > 0.0 && c.constraints.zaru_sigma_radps > 0.0 &&
              c.constraints.nhc_sigma_mps > 0.0,
          "constraints", "zupt_sigma_mps, zaru_sigma_deg_per_h and nhc_sigma_mps must be positive");
  require(c.align.position_sigma_m > 0.0 && c.align.velocity_sigma_mps > 0.0 && c.align.roll_pitch_sigma_rad > 0.0 &&
              c.align.heading_sigma_rad > 0.0,
          "alignment", "initial sigmas must be positive");
  return c;
}

std::size_t imu_capacity(const FilterConfig& c) {
  return static_cast<std::size_t>(c.filter.delay_horizon_s * c.imu.rate_hz * 2.0) + 16;
}

}  // namespace

const char* nav_status_name(NavStatus s) {
  switch (s) {
    case NavStatus::Aligning: return "aligning";
    case NavStatus::Aided: return "aided";
    case NavStatus::Coasting: return "coasting";
    case NavStatus::Degraded: return "degraded";
  }
  return "?";
}

Navigator::Navigator(const FilterConfig& cfg, const MagneticReference* mag_ref)
    : cfg_(validated(cfg)),
      L_(cfg.states),
      mag_ref_(mag_ref),
      imu_(cfg.imu, L_),
      prop_(cfg, L_),
      iekf_(L_, cfg.filter.max_iterations, cfg.filter.convergence_tol),
      static_(cfg.constraints, cfg.imu.rate_hz),
      aligner_(cfg, L_, mag_ref),
      horizon_ns_(s_to_ns(cfg.filter.delay_horizon_s)),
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
      gate_nhc_(chi_square_quantile(cfg.gps.gate_probability, 2)),
      // A vehicle just starting or ending a stop passes for static for a
      // moment; the gate keeps those samples out.
      gate_zupt_(chi_square_quantile(cfg.gps.gate_probability, 3)),
      imu_buf_(imu_capacity(cfg)),
      gps_buf_(64),
      mag_buf_(256),
      records_(1024),
      P_(StateMatrix::Zero(L_.n(), L_.n())) {
  if (cfg.mag.mode != MagMode::Off && mag_ref == nullptr)
    throw std::invalid_argument("mag.mode: the magnetometer is on but no reference field was given ([mag.reference])");
}

Navigator::~Navigator() = default;

void Navigator::push_imu(const ImuSample& s) {
  ++counters_.imu_samples;
  if (!s.w_ib_b_radps.allFinite() || !s.f_b_mps2.allFinite() || (have_out_prev_ && s.t_ns <= out_prev_.t_ns)) {
    ++counters_.imu_rejected;
    return;
  }
  imu_buf_.push(s);
  while (!imu_buf_.empty() && imu_buf_.front().t_ns <= s.t_ns - horizon_ns_) {
    const ImuSample d = imu_buf_.front();
    imu_buf_.pop();
    process_delayed(d);
  }
  if (aligned_) {
    if (imu_buf_.empty()) {
      out_ = x_.nav;
    } else if (corrected_ || !have_out_prev_) {
      repropagate_output();
    } else {
      strapdown_step(out_, increment(x_, out_prev_, s), out_gravity_);
      out_.t_ns = s.t_ns;
    }
    corrected_ = false;
    if (!imu_buf_.empty()) linearize_next(imu_buf_.front());
  }
  out_prev_ = s;
  have_out_prev_ = true;
}

void Navigator::repropagate_output() {
  out_ = x_.nav;
  const ImuSample* prev = &prev_;
  for (std::size_t i = 0; i < imu_buf_.size(); ++i) {
    strapdown_step(out_, increment(x_, *prev, imu_buf_[i]), out_gravity_);
    out_.t_ns = imu_buf_[i].t_ns;
    prev = &imu_buf_[i];
  }
}

void Navigator::push_gps(const GpsSample& g) {
  ++counters_.gps_received;
  const bool finite = std::isfinite(g.lat_rad) && std::isfinite(g.lon_rad) && std::isfinite(g.h_m) &&
                      g.sigma_r_n_m.allFinite() && (g.sigma_r_n_m.array() > 0.0).all() &&
                      (!g.has_velocity || (g.v_n_mps.allFinite() && g.sigma_v_mps > 0.0));
  if (!finite || g.fix == GpsFix::None) {
    ++counters_.gps_invalid;
    return;
  }
  if (aligned_ && g.t_ns < x_.nav.t_ns - half_period_ns_) {
    ++counters_.gps_late;
    return;
  }
  if (!gps_buf_.push(g)) ++counters_.gps_dropped;
}

void Navigator::push_mag(const MagSample& m) {
  ++counters_.mag_received;
  if (!m.B_m_nT.allFinite()) {
    ++counters_.mag_invalid;
    return;
  }
  if (aligned_ && m.t_ns < x_.nav.t_ns - half_period_ns_) {
    ++counters_.mag_late;
    return;
  }
  if (!mag_buf_.push(m)) ++counters_.mag_dropped;
}

Eigen::Vector3d Navigator::calibrated_mag_b(const MagSample& m) const {
  return mag_cal_ * (m.B_m_nT - cfg_.mag.hard_iron_nT);
}

const Eigen::Vector3d& Navigator::reference_field_e(const Eigen::Vector3d& r_e_m, Eigen::Vector3d& B_ref_n) {
  // The field changes by a few nT per km: re-evaluating the model every 100 m
  // keeps it well inside the measurement noise at a fraction of the cost.
  if ((r_e_m - ref_r_e_m_).squaredNorm() > 100.0 * 100.0) {
    const Geodetic g = earth::ecef_to_geodetic(r_e_m);
    ref_B_n_ = mag_ref_->field_n_nT(g, cfg_.decimal_year);
    ref_B_e_ = earth::C_n_e(g.lat_rad, g.lon_rad) * ref_B_n_;
    ref_r_e_m_ = r_e_m;
  }
  B_ref_n = ref_B_n_;
  return ref_B_e_;
}

ImuIncrement Navigator::increment(const FilterState& x, const ImuSample& prev, const ImuSample& cur) const {
  const double dt = ns_to_s(cur.t_ns - prev.t_ns);
  Eigen::Vector3d w0, f0, w1, f1;
  imu_.correct(x, prev, dt, w0, f0);
  imu_.correct(x, cur, dt, w1, f1);
  return cur.increments ? increment_from_deltas(w0, f0, w1, f1, dt) : increment_from_rates(w0, f0, w1, f1, dt);
}

void Navigator::process_delayed(const ImuSample& s) {
  if (!aligned_) {
    while (!gps_buf_.empty() && gps_buf_.front().t_ns <= s.t_ns + half_period_ns_) {
      const GpsSample& g = gps_buf_.front();
      aligner_.add_gps(g);
      if (g.has_velocity) static_.set_gps_speed(g.v_n_mps.norm(), g.sigma_v_mps, g.t_ns);
      gps_buf_.pop();
    }
    add_static(s);
    aligner_.add_imu(s, static_.is_static(s.t_ns));
    while (!mag_buf_.empty() && mag_buf_.front().t_ns <= s.t_ns + half_period_ns_) {
      aligner_.add_mag(calibrated_mag_b(mag_buf_.front()));
      mag_buf_.pop();
    }
    if (aligner_.align(s.t_ns, x_, P_)) {
      aligned_ = true;
      corrected_ = true;
      prev_ = s;
      last_gps_ok_ns_ = s.t_ns;
    }
    return;
  }
  predict(s);
  prev_ = s;
  add_static(s);
  fuse_epoch(s);
}

void Navigator::add_static(const ImuSample& s) {
  // Spread and mean rate are judged on rates, whatever the sample carries;
  // the nominal interval is close enough for that.
  const ImuSample r = as_rate(s, 1.0 / cfg_.imu.rate_hz);
  static_.add(r.w_ib_b_radps, r.f_b_mps2);
}

void Navigator::linearize_next(const ImuSample& s) {
  next_.inc = increment(x_, prev_, s);
  const double dt = next_.inc.dt_s;
  prop_.linearize(next_.step, P_, x_, next_.inc.dv_b_mps / dt, next_.inc.dphi_b_rad / dt, imu_);
  next_.t_ns = s.t_ns;
  next_.prev_t_ns = prev_.t_ns;
}

void Navigator::predict(const ImuSample& s) {
  const double dt = ns_to_s(s.t_ns - prev_.t_ns);
  if (dt * cfg_.imu.rate_hz > 1.5) ++counters_.imu_gaps;
  if (next_.t_ns != s.t_ns || next_.prev_t_ns != prev_.t_ns) linearize_next(s);
  if (observer_) {
    StateMatrix Phi;
    prop_.transition(Phi, x_, next_.inc.dv_b_mps / dt, next_.inc.dphi_b_rad / dt, dt, imu_);
    observer_->on_transition(s.t_ns, Phi);
  }
  prop_.propagate(P_, next_.step, dt);
  strapdown_step(x_.nav, next_.inc, gravity_);
  x_.nav.t_ns = s.t_ns;
  next_.t_ns = INT64_MIN;
}

int Navigator::collect_gps(const ImuSample& s, const MeasurementModel** models, double* gates) {
  gps_in_epoch_ = false;
  while (!gps_buf_.empty() && gps_buf_.front().t_ns <= s.t_ns + half_period_ns_) {
    if (gps_buf_.front().t_ns < s.t_ns - half_period_ns_) {
      ++counters_.gps_late;
    } else {
      epoch_gps_ = gps_buf_.front();
      gps_in_epoch_ = true;
    }
    gps_buf_.pop();
  }
  if (!gps_in_epoch_) return 0;
  const GpsSample& g = epoch_gps_;
  if (g.has_velocity) static_.set_gps_speed(g.v_n_mps.norm(), g.sigma_v_mps, g.t_ns);
  const Eigen::Matrix3d C_n_e = earth::C_n_e(g.lat_rad, g.lon_rad);
  const double dt = ns_to_s(g.t_ns - s.t_ns);
  // The acceleration carries the velocity to the time of validity.
  const ImuSample rate = as_rate(s, 1.0 / cfg_.imu.rate_hz);
  Eigen::Vector3d w, f;
  imu_.correct(x_, rate, 0.0, w, f);
  const Eigen::Vector3d a_e = x_.nav.q_b_e * f + gravity_.at(x_.nav.r_e_m) -
                              2.0 * earth::omega_ie_e().cross(x_.nav.v_e_mps);
  const Eigen::Vector3d sig = g.sigma_r_n_m.cwiseMax(cfg_.gps.min_sigma_m);
  gps_pos_.set(earth::geodetic_to_ecef({g.lat_rad, g.lon_rad, g.h_m}),
               C_n_e * sig.cwiseAbs2().asDiagonal() * C_n_e.transpose(), dt);
  int k = 0;
  models[k] = &gps_pos_;
  gates[k++] = gate_gps_pos_;
  if (cfg_.gps.fuse_velocity && g.has_velocity) {
    gps_vel_.set(C_n_e * g.v_n_mps, g.sigma_v_mps * g.sigma_v_mps * Eigen::Matrix3d::Identity(), dt, rate, a_e);
    if (!g.has_vertical_velocity) gps_vel_.set_horizontal_only(C_n_e);
    models[k] = &gps_vel_;
    gates[k++] = g.has_vertical_velocity ? gate_gps_vel_ : gate_gps_vel_h_;
  }
  return k;
}

int Navigator::collect_mag(const ImuSample& s, const MeasurementModel** models, double* gates) {
  bool have = false;
  MagSample m;
  while (!mag_buf_.empty() && mag_buf_.front().t_ns <= s.t_ns + half_period_ns_) {
    m = mag_buf_.front();
    have = true;
    mag_buf_.pop();
  }
  if (!have || cfg_.mag.mode == MagMode::Off) return 0;
  if (last_mag_fused_ns_ != INT64_MIN &&
      s.t_ns - last_mag_fused_ns_ < s_to_ns(1.0 / cfg_.mag.fuse_rate_hz) - half_period_ns_)
    return 0;
  const Eigen::Vector3d B_b = calibrated_mag_b(m);
  Eigen::Vector3d B_ref_n;
  const Eigen::Vector3d B_ref_e = reference_field_e(x_.nav.r_e_m, B_ref_n);
  const Geodetic g = earth::ecef_to_geodetic(x_.nav.r_e_m);
  const Eigen::Matrix3d C_b_n = earth::C_n_e(g.lat_rad, g.lon_rad).transpose() * x_.nav.q_b_e.toRotationMatrix();
  switch (mag_gate(B_b - x_.mag_bias_b_nT, C_b_n, B_ref_n, cfg_.mag.magnitude_gate_nT, cfg_.mag.dip_gate_rad)) {
    case MagGate::Magnitude: ++counters_.mag_gate_magnitude; return 0;
    case MagGate::Dip: ++counters_.mag_gate_dip; return 0;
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

int Navigator::collect_constraints(const ImuSample& s, const MeasurementModel** models, double* gates) {
  const ConstraintConfig& c = cfg_.constraints;
  if (last_constraint_ns_ != INT64_MIN && s.t_ns - last_constraint_ns_ < s_to_ns(1.0 / c.nhc_rate_hz) - half_period_ns_)
    return 0;
  last_constraint_ns_ = s.t_ns;
  int k = 0;
  // Without GPS the IMU cannot tell rest from a smooth constant-speed run,
  // nor, for a moment, from a smooth start; the filter's own speed, which
  // integrates the start's acceleration at once, can, within its uncertainty.
  const double sigma_v = std::sqrt(P_.block<3, 3>(L_.at(Block::Vel), L_.at(Block::Vel)).trace() / 3.0);
  if (static_.is_static(s.t_ns) && x_.nav.v_e_mps.norm() < c.static_max_speed_mps + 3.0 * sigma_v) {
    if (c.zupt) {
      zupt_.set(c.zupt_sigma_mps);
      models[k] = &zupt_;
      gates[k++] = gate_zupt_;
    }
    if (c.zaru) {
      // The window mean still carries the angle random walk of its samples.
      const double arw = cfg_.imu.gyro_arw_rad_per_sqrts;
      const double sigma = std::sqrt(c.zaru_sigma_radps * c.zaru_sigma_radps + arw * arw / c.static_window_s);
      zaru_.set(static_.mean_w(), sigma);
      models[k] = &zaru_;
      gates[k++] = gate_zupt_;
    }
  } else if (c.nhc && x_.nav.v_e_mps.norm() > c.nhc_min_speed_mps) {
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

bool Navigator::healthy() const {
  return x_.nav.r_e_m.allFinite() && x_.nav.v_e_mps.allFinite() && x_.nav.q_b_e.coeffs().allFinite() &&
         P_.allFinite() && (P_.diagonal().array() > 0.0).all();
}

void Navigator::fuse_epoch(const ImuSample& s) {
  const MeasurementModel* models[kMaxModelsPerEpoch];
  double gates[kMaxModelsPerEpoch];
  int k = collect_gps(s, models, gates);
  k += collect_mag(s, models + k, gates + k);
  k += collect_constraints(s, models + k, gates + k);
  if (k == 0) return;

  const FilterState x_before = x_;
  const StateMatrix P_before = P_;
  const UpdateStats st = iekf_.update(x_, P_, models, k, gates);
  ++counters_.updates;
  counters_.iterations += st.iterations;
  if (st.numerical_fault || !healthy()) {
    x_ = x_before;
    P_ = P_before;
    ++counters_.numerical_faults;
    last_fault_ns_ = s.t_ns;
    return;
  }
  record(s.t_ns, st);
  bool any = false, gps_ok = false, gps_seen = false;
  for (int i = 0; i < k; ++i) {
    any |= st.outcome[i].accepted;
    if (st.outcome[i].type == MeasType::GpsPos) {
      gps_seen = true;
      gps_ok = st.outcome[i].accepted;
    }
  }
  corrected_ |= any;
  if (gps_seen) {
    if (gps_ok) {
      last_gps_ok_ns_ = s.t_ns;
    } else if (ns_to_s(s.t_ns - last_gps_ok_ns_) > cfg_.gps.reset_after_rejected_s) {
      reset_to_gps(epoch_gps_);
    }
  }
  if (observer_ && any) {
    const MeasurementModel* acc[kMaxModelsPerEpoch];
    int na = 0;
    for (int i = 0; i < k; ++i)
      if (st.outcome[i].accepted) acc[na++] = models[i];
    MeasVector r;
    JacobianMatrix H;
    MeasMatrix R;
    int m = 0;
    for (int i = 0; i < na; ++i) m += acc[i]->dim();
    r.setZero(m);
    H.setZero(m, L_.n());
    R.setZero(m, m);
    for (int i = 0, row = 0; i < na; row += acc[i]->dim(), ++i) {
      acc[i]->evaluate(x_, row, r, H);
      acc[i]->noise(row, R);
    }
    observer_->on_measurement(s.t_ns, H, R);
  }
}

void Navigator::reset_to_gps(const GpsSample& g) {
  const Eigen::Matrix3d C_n_e = earth::C_n_e(g.lat_rad, g.lon_rad);
  const double dt = ns_to_s(x_.nav.t_ns - g.t_ns);
  const Eigen::Vector3d v_e = g.has_velocity ? Eigen::Vector3d(C_n_e * g.v_n_mps) : x_.nav.v_e_mps;
  x_.nav.r_e_m = earth::geodetic_to_ecef({g.lat_rad, g.lon_rad, g.h_m}) + v_e * dt -
                 x_.nav.q_b_e * x_.lever_arm_b_m;
  x_.nav.v_e_mps = v_e;
  const int ip = L_.at(Block::Pos), iv = L_.at(Block::Vel);
  for (int b : {ip, iv}) {
    P_.middleRows<3>(b).setZero();
    P_.middleCols<3>(b).setZero();
  }
  const Eigen::Vector3d sig = g.sigma_r_n_m.cwiseMax(cfg_.gps.min_sigma_m);
  P_.block<3, 3>(ip, ip) = C_n_e * sig.cwiseAbs2().asDiagonal() * C_n_e.transpose();
  const double sv = g.has_velocity ? g.sigma_v_mps : cfg_.align.velocity_sigma_mps;
  P_.block<3, 3>(iv, iv) = sv * sv * Eigen::Matrix3d::Identity();
  ++counters_.gps_resets;
  last_reset_ns_ = last_gps_ok_ns_ = x_.nav.t_ns;
  corrected_ = true;
}

void Navigator::record(std::int64_t t_ns, const UpdateStats& st) {
  for (int i = 0; i < st.models; ++i) {
    const ModelOutcome& o = st.outcome[i];
    const int t = static_cast<int>(o.type);
    ++(o.accepted ? counters_.fused[t] : counters_.rejected[t]);
    records_.push(UpdateRecord{t_ns, o.type, o.dim, o.nis, o.accepted});
  }
}

int Navigator::drain_updates(UpdateRecord* out, int max) {
  int n = 0;
  while (n < max && !records_.empty()) {
    out[n++] = records_.front();
    records_.pop();
  }
  return n;
}

NavStatus Navigator::status() const {
  if (!aligned_) return NavStatus::Aligning;
  const std::int64_t t = x_.nav.t_ns;
  const std::int64_t recent = 5'000'000'000;
  if ((last_fault_ns_ != INT64_MIN && t - last_fault_ns_ < recent) ||
      (last_reset_ns_ != INT64_MIN && t - last_reset_ns_ < recent))
    return NavStatus::Degraded;
  return t - last_gps_ok_ns_ < 2'000'000'000 ? NavStatus::Aided : NavStatus::Coasting;
}

bool Navigator::solution(Solution& out) const {
  if (!aligned_) return false;
  const Eigen::Matrix3d C_b_e = out_.q_b_e.toRotationMatrix();
  const Eigen::Vector3d& l = cfg_.filter.output_point_b_m;
  out.t_ns = out_.t_ns;
  out.status = status();
  out.r_e_m = out_.r_e_m + C_b_e * l;
  out.position = earth::ecef_to_geodetic(out.r_e_m);
  const Eigen::Matrix3d C_e_n = earth::C_n_e(out.position.lat_rad, out.position.lon_rad).transpose();
  Eigen::Vector3d w, f;
  imu_.correct(x_, as_rate(out_prev_, 1.0 / cfg_.imu.rate_hz), 0.0, w, f);
  const Eigen::Vector3d w_eb_b = w - C_b_e.transpose() * earth::omega_ie_e();
  out.v_n_mps = C_e_n * (out_.v_e_mps + C_b_e * w_eb_b.cross(l));
  const Eigen::Matrix3d C_v_n = C_e_n * C_b_e * cfg_.imu.C_b_v.transpose();
  out.rpy_rad = C_b_n_to_euler(C_v_n);

  // The covariance is the delayed estimate's; carry it over the horizon to
  // the output time, as one step of the error dynamics (the sensor-error
  // couplings included: a tilt error and the accelerometer bias that hides
  // it cancel), so that the uncertainty matches the solution it goes with.
  // The dynamics are those of the delayed filter's next step, which it has
  // already linearized at this P and x; with no sample waiting the output is
  // the delayed estimate itself.
  const double dt = ns_to_s(out_.t_ns - x_.nav.t_ns);
  const Eigen::Matrix<double, 9, 9> P = next_.t_ns == INT64_MIN
                                            ? Eigen::Matrix<double, 9, 9>(P_.topLeftCorner<9, 9>())
                                            : prop_.propagate_nav(P_, next_.step, dt);
  // To NED, block by block: fixed-size 3 x 3 products instead of a 9 x 9
  // block-diagonal rotation through Eigen's general product, the blocks
  // below the diagonal as the transposes of those above.
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) {
      out.P_nav_n.block<3, 3>(3 * i, 3 * j) = C_e_n * P.block<3, 3>(3 * i, 3 * j) * C_e_n.transpose();
      if (j > i) out.P_nav_n.block<3, 3>(3 * j, 3 * i) = out.P_nav_n.block<3, 3>(3 * i, 3 * j).transpose();
    }
  out.sigma_r_n_m = out.P_nav_n.diagonal().segment<3>(0).cwiseSqrt();
  out.sigma_v_n_mps = out.P_nav_n.diagonal().segment<3>(3).cwiseSqrt();
  // Euler-angle errors from the rotation-vector error in NED: psi_n = M d(rpy).
  const double cp = std::cos(out.rpy_rad.y()), sp = std::sin(out.rpy_rad.y());
  const double cy = std::cos(out.rpy_rad.z()), sy = std::sin(out.rpy_rad.z());
  Eigen::Matrix3d M;
  M << cy * cp, -sy, 0.0,
       sy * cp, cy, 0.0,
       -sp, 0.0, 1.0;
  const Eigen::Matrix3d Minv = M.inverse();
  out.sigma_rpy_rad = (Minv * out.P_nav_n.block<3, 3>(6, 6) * Minv.transpose()).diagonal().cwiseSqrt();
  out.estimate = x_;
  out.sigma = P_.diagonal().cwiseSqrt();
  return true;
}

}  // namespace navd

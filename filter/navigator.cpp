#include "filter/navigator.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/plausibility.h"
#include "filter/config_check.h"
#include "filter/earth.h"
#include "filter/rotation.h"
#include "filter/strapdown.h"

namespace navd {
namespace {

const FilterConfig& validated(const FilterConfig& c) {
  const std::vector<ConfigProblem> problems = validate(c);
  if (!problems.empty()) throw std::invalid_argument(problems.front().key + ": " + problems.front().reason);
  return c;
}

// An interval over 1.5 nominal periods lost a sample: jitter stays well inside.
constexpr double kGapPeriods = 1.5;
// Status: a fault or a reset within this long makes the solution degraded;
// without an accepted GPS fix for this long it is coasting.
constexpr std::int64_t kDegradedAfterFault_ns = 5'000'000'000;
constexpr std::int64_t kCoastingAfterGps_ns = 2'000'000'000;
// A run of rejections inflates the attitude covariance only above this
// speed (Navigator::inflate_nav): a walker's slowest pace, far above a
// standing vehicle's filter speed.
constexpr double kInflateAttitudeSpeed_mps = 0.5;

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
      imu_(cfg.imu, L_),
      prop_(cfg, L_),
      iekf_(L_, cfg.filter.max_iterations, cfg.filter.convergence_tol),
      static_(cfg.constraints, cfg.imu.rate_hz),
      aligner_(cfg, L_, mag_ref),
      half_period_ns_(s_to_ns(0.5 / cfg.imu.rate_hz)),
      collector_(cfg_, L_, imu_, mag_ref),
      gps_check_(consistency_config(cfg.gps)),
      gps_vel_check_(consistency_config(cfg.gps, true)),
      delay_(cfg),
      records_(kMaxUpdateRecords),
      P_(StateMatrix::Zero(L_.n(), L_.n())),
      out_(imu_, cfg.imu.C_b_v, cfg.imu.max_gap_s) {
  if (cfg.mag.mode != MagMode::Off && mag_ref == nullptr)
    throw std::invalid_argument("mag.mode: the magnetometer is on but no reference field was given ([mag.reference])");
}

Navigator::~Navigator() = default;

SensorErrors Navigator::sensor_errors() const {
  SensorErrors e;
  if (!aligned_) return e;
  e.n = L_.n() - kNavErrorStates;
  StateVector all = StateVector::Zero(L_.n());
  for (int b = static_cast<int>(Block::AccelBias); b < kBlockCount; ++b)
    if (L_.has(static_cast<Block>(b))) block_values(x_, static_cast<Block>(b), all.data() + L_.at(static_cast<Block>(b)));
  e.x = all.tail(e.n);
  e.P = P_.bottomRightCorner(e.n, e.n);
  return e;
}

bool Navigator::set_initial_sensor_errors(const SensorErrors& e) {
  if (aligned_ || !usable(e, L_)) return false;
  initial_errors_ = e;
  return true;
}

void Navigator::apply_initial_sensor_errors() {
  if (initial_errors_.n == 0) return;
  const SensorErrors& e = initial_errors_;
  const auto taken = [&](int i) {
    return !(L_.has(Block::AccelTemp) && i >= L_.at(Block::AccelTemp) && i < L_.at(Block::AccelTemp) + 3);
  };
  StateVector all = StateVector::Zero(L_.n());
  all.tail(e.n) = e.x;
  for (int b = static_cast<int>(Block::AccelBias); b < kBlockCount; ++b) {
    const Block blk = static_cast<Block>(b);
    if (L_.has(blk) && blk != Block::AccelTemp) set_block_values(x_, blk, all.data() + L_.at(blk));
  }
  for (int i = kNavErrorStates; i < L_.n(); ++i) {
    if (!taken(i)) continue;
    for (int j = 0; j < L_.n(); ++j) {
      const double v = j >= kNavErrorStates && taken(j) ? e.P(i - kNavErrorStates, j - kNavErrorStates) : 0.0;
      P_(i, j) = v;
      P_(j, i) = v;
    }
  }
}

void Navigator::push_imu(const ImuSample& s) {
  ++counters_.imu_samples;
  if (!plausible_imu(s, 1.0 / cfg_.imu.rate_hz)) {
    // The sample is bridged as a gap would be; the solution says degraded.
    ++counters_.imu_rejected;
    last_fault_ns_ = s.t_ns;
    return;
  }
  if (out_.has_newest() && s.t_ns <= out_.newest().t_ns) {
    ++counters_.imu_rejected;
    return;
  }
  if (s.has_temperature && !plausible_temperature(s.temp_a_C)) {
    // The rates and forces are whole: use them, without the temperature.
    ++counters_.imu_temp_invalid;
    ImuSample t = s;
    t.has_temperature = false;
    accept_imu(t);
    return;
  }
  accept_imu(s);
}

void Navigator::accept_imu(const ImuSample& s) {
  if (s.flags.saturated) {
    ++counters_.imu_saturated;
    return;
  }
  if (s.flags.stale) ++counters_.imu_stale;
  if (delay_.imu.full()) {
    ++counters_.imu_overflow;
    const ImuSample d = delay_.imu.front();
    delay_.imu.pop();
    process_delayed(d);
  }
  delay_.imu.push(s);
  while (delay_.imu_due(s.t_ns)) {
    const ImuSample d = delay_.imu.front();
    delay_.imu.pop();
    process_delayed(d);
  }
  if (!aligned_) {
    out_.observe(s);
    return;
  }
  out_.advance(x_, prev_, delay_.imu, s, corrected_);
  corrected_ = false;
  if (!delay_.imu.empty()) linearize_next(delay_.imu.front());
}

void Navigator::push_gps(const GpsSample& g) {
  ++counters_.gps_received;
  // plausible_gps refuses non-finite coordinates and velocities too.
  const bool sigmas = g.sigma_r_n_m.allFinite() && (g.sigma_r_n_m.array() > 0.0).all() &&
                      (!g.has_velocity || g.sigma_v_mps > 0.0);
  if (!sigmas || !plausible_gps(g) || g.fix == GpsFix::None) {
    ++counters_.gps_invalid;
    return;
  }
  if (g.flags.stale) ++counters_.gps_stale;
  // Late by its stamp and by its time of validity (EpochCollector), or out
  // of order.
  if (!in_order(std::max(g.t_ns, g.t_ns + gps_offset_ns()), last_gps_in_ns_)) {
    ++counters_.gps_late;
    return;
  }
  if (!delay_.gps.push(g)) ++counters_.gps_dropped;
}

std::int64_t Navigator::gps_offset_ns() const {
  return s_to_ns(aligned_ ? x_.gps_time_offset_s : cfg_.gps.time_offset_s);
}

bool Navigator::in_order(std::int64_t t_ns, std::int64_t& last_in_ns) const {
  // A sample not after the previous one of its sensor (a duplicate, or out
  // of order) would meet it in one epoch, where only one of them is fused:
  // the first stays.
  if ((aligned_ && t_ns < x_.nav.t_ns - half_period_ns_) || t_ns <= last_in_ns) return false;
  last_in_ns = t_ns;
  return true;
}

void Navigator::push_mag(const MagSample& m) {
  ++counters_.mag_received;
  if (!plausible_mag(m)) {
    ++counters_.mag_invalid;
    return;
  }
  if (m.flags.saturated) {
    ++counters_.mag_saturated;
    return;
  }
  if (m.flags.stale) ++counters_.mag_stale;
  if (!in_order(m.t_ns, last_mag_in_ns_)) {
    ++counters_.mag_late;
    return;
  }
  if (!delay_.mag.push(m)) ++counters_.mag_dropped;
}

void Navigator::process_delayed(const ImuSample& s) {
  // The static window must be contiguous samples.
  if (s.flags.stale) static_.reset();
  if (!aligned_) {
    const std::int64_t offset_ns = gps_offset_ns();
    while (!delay_.gps.empty() && delay_.gps.front().t_ns + offset_ns <= s.t_ns + half_period_ns_) {
      const GpsSample& g = delay_.gps.front();
      aligner_.add_gps(g);
      if (g.has_velocity) static_.set_gps_speed(g.v_n_mps.norm(), g.sigma_v_mps, g.t_ns + offset_ns);
      delay_.gps.pop();
    }
    add_static(s);
    aligner_.add_imu(s, static_.is_static(s.t_ns));
    while (!delay_.mag.empty() && delay_.mag.front().t_ns <= s.t_ns + half_period_ns_) {
      aligner_.add_mag(collector_.calibrated_mag_b(delay_.mag.front()));
      delay_.mag.pop();
    }
    if (aligner_.align(s.t_ns, x_, P_)) {
      apply_initial_sensor_errors();
      aligned_ = true;
      corrected_ = true;
      prev_ = s;
      last_gps_ok_ns_ = s.t_ns;
    }
    return;
  }
  const std::int64_t previous_t_ns = prev_.t_ns;
  predict(s);
  prev_ = s;
  add_static(s);
  fuse_epoch(s, previous_t_ns);
}

void Navigator::add_static(const ImuSample& s) {
  // Spread and mean rate are judged on rates, whatever the sample carries;
  // the nominal interval is close enough for that.
  const ImuSample r = as_rate(s, 1.0 / cfg_.imu.rate_hz);
  static_.add(r.w_ib_b_radps, r.f_b_mps2);
}

void Navigator::linearize_next(const ImuSample& s) {
  next_.inc = imu_increment(imu_, x_, prev_, s);
  const double dt = next_.inc.dt_s;
  prop_.linearize(next_.step, P_, x_, next_.inc.dv_b_mps / dt, next_.inc.dphi_b_rad / dt, imu_);
  next_.t_ns = s.t_ns;
  next_.prev_t_ns = prev_.t_ns;
}

void Navigator::predict(const ImuSample& s) {
  const double dt = ns_to_s(s.t_ns - prev_.t_ns);
  if (dt * cfg_.imu.rate_hz > kGapPeriods) ++counters_.imu_gaps;
  if (next_.t_ns != s.t_ns || next_.prev_t_ns != prev_.t_ns) linearize_next(s);
  if (observer_) {
    StateMatrix Phi;
    prop_.transition(Phi, x_, next_.inc.dv_b_mps / dt, next_.inc.dphi_b_rad / dt, dt, imu_);
    observer_->on_transition(s.t_ns, Phi);
  }
  prop_.propagate(P_, next_.step, dt);
  if (navigation_step(x_.nav, next_.inc, gravity_, cfg_.imu.max_gap_s)) ++counters_.imu_coasted;
  turned_rad_ += std::abs((x_.nav.q_b_e * next_.inc.dphi_b_rad).dot(x_.nav.r_e_m.normalized()));
  x_.nav.t_ns = s.t_ns;
  next_.t_ns = INT64_MIN;
}

bool Navigator::healthy() const {
  return x_.nav.r_e_m.allFinite() && x_.nav.v_e_mps.allFinite() && x_.nav.q_b_e.coeffs().allFinite() &&
         P_.allFinite() && (P_.diagonal().array() > 0.0).all();
}

void Navigator::fuse_epoch(const ImuSample& s, std::int64_t previous_t_ns) {
  const MeasurementModel* models[kMaxModelsPerEpoch];
  double gates[kMaxModelsPerEpoch];
  const int k =
      collector_.collect(s, {x_, P_, delay_, static_, gravity_, counters_, previous_t_ns}, models, gates);
  if (k == 0) return;

  const FilterState x_before = x_;
  const StateMatrix P_before = P_;
  iekf_.set_consider(Block::LeverArm, turned_rad_ < cfg_.gps.lever_arm_turn_rad);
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
      const GpsFix fix = collector_.epoch_gps().fix;
      const double inflation = gps_check_.observe(st.outcome[i].nis, st.outcome[i].dim, gates[i], gps_ok,
                                                  fix == GpsFix::RtkFixed || fix == GpsFix::RtkFloat);
      prop_.set_white_noise_scale(gps_check_.noise_scale());
      counters_.imu_noise_scale = std::sqrt(gps_check_.noise_scale());
      if (inflation > 1.0) inflate_nav(inflation);
      collector_.set_gps_variance_scale(gps_check_.variance_scale());
      counters_.gps_sigma_scale = std::sqrt(gps_check_.variance_scale());
      counters_.gps_inflations = gps_check_.inflations() + gps_vel_check_.inflations();
    } else if (st.outcome[i].type == MeasType::GpsVel) {
      const double inflation = gps_vel_check_.observe(st.outcome[i].nis, st.outcome[i].dim, gates[i],
                                                      st.outcome[i].accepted);
      if (inflation > 1.0) inflate_nav(inflation);
      collector_.set_gps_velocity_variance_scale(gps_vel_check_.variance_scale());
      counters_.gps_velocity_sigma_scale = std::sqrt(gps_vel_check_.variance_scale());
      counters_.gps_inflations = gps_check_.inflations() + gps_vel_check_.inflations();
    }
  }
  corrected_ |= any;
  if (gps_seen) {
    if (gps_ok) {
      last_gps_ok_ns_ = s.t_ns;
    } else if (ns_to_s(s.t_ns - last_gps_ok_ns_) > cfg_.gps.reset_after_rejected_s) {
      reset_to_gps(collector_.epoch_gps());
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

void Navigator::inflate_nav(double factor) {
  // D P D with D = sqrt(factor) on the position, velocity and attitude
  // rows: their variances grow by the factor, their correlations (with each
  // other and the sensor errors) are kept, and P stays positive definite.
  // The attitude too while moving: a run of rejections is most often a tilt
  // or heading error shown up in a turn, and only an attitude with room to
  // move lets the next fix correct it instead of bending the velocity. Not
  // standing (below kInflateAttitudeSpeed_mps), where a heading error moves
  // the position only through the lever arm: an outlier after the inflation
  // would turn the heading (seen: 170 deg at the end of a rough car drive,
  // after a 2 m multipath jump).
  const double k = std::sqrt(factor);
  const bool moving = x_.nav.v_e_mps.norm() > kInflateAttitudeSpeed_mps;
  for (int b : {L_.at(Block::Pos), L_.at(Block::Vel), L_.at(Block::Att)}) {
    if (b == L_.at(Block::Att) && !moving) continue;
    P_.middleRows<3>(b) *= k;
    P_.middleCols<3>(b) *= k;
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
  const Eigen::Vector3d sig = g.sigma_r_n_m.cwiseMax(gps_sigma_floor_m(cfg_.gps, g.fix));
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
  if ((last_fault_ns_ != INT64_MIN && t - last_fault_ns_ < kDegradedAfterFault_ns) ||
      (last_reset_ns_ != INT64_MIN && t - last_reset_ns_ < kDegradedAfterFault_ns))
    return NavStatus::Degraded;
  return t - last_gps_ok_ns_ < kCoastingAfterGps_ns ? NavStatus::Aided : NavStatus::Coasting;
}

bool Navigator::solution(Solution& out) const {
  if (!aligned_) return false;
  const NavState& o = out_.state();
  const Eigen::Matrix3d C_b_e = o.q_b_e.toRotationMatrix();
  const Eigen::Vector3d& l = cfg_.filter.output_point_b_m;
  out.t_ns = o.t_ns;
  out.status = status();
  out.r_e_m = o.r_e_m + C_b_e * l;
  out.position = earth::ecef_to_geodetic(out.r_e_m);
  const Eigen::Matrix3d C_e_n = earth::C_n_e(out.position.lat_rad, out.position.lon_rad).transpose();
  Eigen::Vector3d w, f;
  imu_.correct(x_, as_rate(out_.newest(), 1.0 / cfg_.imu.rate_hz), 0.0, w, f);
  const Eigen::Vector3d w_eb_b = w - C_b_e.transpose() * earth::omega_ie_e();
  out.v_n_mps = C_e_n * (o.v_e_mps + C_b_e * w_eb_b.cross(l));
  const Eigen::Matrix3d C_v_n = C_e_n * C_b_e * cfg_.imu.C_b_v.transpose();
  out.rpy_rad = C_b_n_to_euler(C_v_n);

  // The covariance is the delayed estimate's; carry it over the horizon to
  // the output time, as one step of the error dynamics (the sensor-error
  // couplings included: a tilt error and the accelerometer bias that hides
  // it cancel), so that the uncertainty matches the solution it goes with.
  // The dynamics are those of the delayed filter's next step, which it has
  // already linearized at this P and x; with no sample waiting the output is
  // the delayed estimate itself.
  const double dt = ns_to_s(o.t_ns - x_.nav.t_ns);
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
  out.jump = out_.last_jump();
  return true;
}

}  // namespace navd

#include "filter/alignment.h"

#include "core/units.h"
#include "filter/earth.h"
#include "filter/fuse_mag.h"
#include "filter/magnetic_field.h"
#include "filter/rotation.h"

namespace navd {
namespace {

// Fixes further apart than this do not give a track velocity: a 1 Hz
// receiver with one fix lost is the slowest that still does. Nearer than the
// minimum the differenced positions' noise (2 cm over 0.1 s is 0.3 m/s, 6 deg
// of course at 3 m/s) would swamp the track.
constexpr std::int64_t kTrackFromFixesMax_ns = 1'500'000'000;
constexpr std::int64_t kTrackFromFixesMin_ns = 900'000'000;
// A fix older than this is too old to align on (one period of a 1 Hz receiver).
constexpr std::int64_t kFreshFix_ns = 1'000'000'000;
// In motion, roll is not observable from the velocity and pitch only from its
// vertical part: the initial tilt sigma is at least this.
constexpr double kInMotionTiltSigma_rad = 2.0 * kDegToRad;

}  // namespace

Aligner::Aligner(const FilterConfig& cfg, const StateLayout& L, const MagneticReference* mag_ref)
    : cfg_(cfg), L_(L), mag_ref_(mag_ref) {}

void Aligner::add_imu(const ImuSample& s, bool is_static) {
  last_t_ns_ = s.t_ns;
  if (s.has_temperature) {
    have_temp_ = true;
    temp_C_ = s.temp_a_C;
  }
  if (!is_static) {
    if (static_since_ns_ >= 0 && n_f_ > 0 && ns_to_s(last_t_ns_ - static_since_ns_) >= cfg_.align.static_duration_s) {
      const Eigen::Vector3d f = sum_f_ / n_f_;
      level_roll_ = std::atan2(-f.y(), -f.z());
      level_pitch_ = std::atan2(f.x(), std::hypot(f.y(), f.z()));
      have_level_ = true;
    }
    static_since_ns_ = -1;
    sum_f_.setZero();
    sum_B_.setZero();
    n_f_ = n_B_ = 0;
    return;
  }
  if (static_since_ns_ < 0) static_since_ns_ = s.t_ns;
  // Increments are levelled like rates: only the direction of f matters.
  sum_f_ += s.f_b_mps2;
  ++n_f_;
}

void Aligner::add_mag(const Eigen::Vector3d& B_b_nT) {
  if (static_since_ns_ < 0) return;
  sum_B_ += B_b_nT;
  ++n_B_;
}

void Aligner::add_gps(const GpsSample& g) {
  // A receiver without velocity (e.g. a GNSS position file) still shows the
  // vehicle's track through fixes a second apart; between two such the last
  // track velocity stands.
  const GpsSample prev = gps_;
  gps_ = g;
  if (g.has_velocity && have_gps_ && prev.has_velocity && g.t_ns > prev.t_ns &&
      g.t_ns - prev.t_ns <= kFreshFix_ns)
    a_n_mps2_ = (g.v_n_mps - prev.v_n_mps) / ns_to_s(g.t_ns - prev.t_ns);
  have_gps_ = true;
  if (g.has_velocity) {
    derived_ = false;
    return;
  }
  if (!have_base_ || g.t_ns - base_.t_ns > kTrackFromFixesMax_ns || g.t_ns <= base_.t_ns) {
    base_ = g;
    have_base_ = true;
    derived_ = false;
    return;
  }
  if (g.t_ns - base_.t_ns >= kTrackFromFixesMin_ns) {
    const Eigen::Vector3d dr_e = earth::geodetic_to_ecef({g.lat_rad, g.lon_rad, g.h_m}) -
                                 earth::geodetic_to_ecef({base_.lat_rad, base_.lon_rad, base_.h_m});
    gps_.v_n_mps = earth::C_n_e(g.lat_rad, g.lon_rad).transpose() * dr_e / ns_to_s(g.t_ns - base_.t_ns);
    gps_.has_velocity = true;
    gps_.has_vertical_velocity = false;
    derived_ = true;
    base_ = g;
  } else if (derived_) {
    gps_.v_n_mps = prev.v_n_mps;
    gps_.has_velocity = true;
    gps_.has_vertical_velocity = false;
  }
}

void prior_covariance(const FilterConfig& cfg, const StateLayout& L, const Eigen::Matrix3d& C_n_e,
                      double rp_sigma, StateMatrix& P) {
  const AlignConfig& a = cfg.align;
  const ImuConfig& imu = cfg.imu;
  P.setZero(L.n(), L.n());
  const auto var = [&](Block b, double sigma) {
    if (L.has(b)) P.diagonal().segment(L.at(b), block_size(b)).setConstant(sigma * sigma);
  };
  var(Block::Pos, a.position_sigma_m);
  var(Block::Vel, a.velocity_sigma_mps);
  const Eigen::Vector3d att_var(rp_sigma * rp_sigma, rp_sigma * rp_sigma, a.heading_sigma_rad * a.heading_sigma_rad);
  P.block<3, 3>(L.at(Block::Att), L.at(Block::Att)) = C_n_e * att_var.asDiagonal() * C_n_e.transpose();
  // The config's sigma plus the calibration's own variance, per axis.
  const auto imu_var = [&](Block b, double sigma, const auto& calibration_var) {
    if (L.has(b)) P.diagonal().segment(L.at(b), block_size(b)).array() = sigma * sigma + calibration_var.array();
  };
  const CalibrationPrior& c = imu.calibration_prior;
  imu_var(Block::AccelBias, imu.accel_bias_sigma_mps2, c.accel_bias_var_mps2_2);
  imu_var(Block::GyroBias, imu.gyro_bias_sigma_radps, c.gyro_bias_var_radps_2);
  imu_var(Block::AccelScale, imu.accel_scale_sigma, c.accel_scale_var);
  imu_var(Block::AccelNonorth, imu.accel_nonorth_sigma, c.accel_nonorth_var);
  imu_var(Block::GyroScale, imu.gyro_scale_sigma, c.gyro_scale_var);
  imu_var(Block::GyroMisalign, imu.gyro_misalign_sigma, c.gyro_misalign_var);
  var(Block::AccelTemp, imu.temp_initial_sigma_C);
  var(Block::MagBias, cfg.mag.bias_sigma_nT);
  var(Block::LeverArm, cfg.gps.lever_arm_sigma_m);
  var(Block::GpsTimeOffset, cfg.gps.time_offset_sigma_s);
  var(Block::Mount, imu.mount_sigma_rad);
}

void Aligner::correlate_with_time_offset(const Eigen::Vector3d& v_e, const Eigen::Vector3d& a_e,
                                         StateMatrix& P) const {
  // An offset error e moves the carried fix by -v e and its velocity by
  // -a e: the covariance of that map of the offset's prior, which lets the
  // first fixes correct the offset instead of the velocity (a 0.2 s offset
  // while accelerating at 2 m/s^2 is 0.4 m/s, four times the alignment's
  // velocity sigma).
  // Pos and Vel are packed side by side (filter/state_layout.h).
  const int ip = L_.at(Block::Pos), it = L_.at(Block::GpsTimeOffset);
  const double s2 = P(it, it);
  Eigen::Matrix<double, 6, 1> J;
  J << -v_e, -a_e;
  P.block<6, 6>(ip, ip) += J * J.transpose() * s2;
  P.block<6, 1>(ip, it) = J * s2;
  P.block<1, 6>(it, ip) = (J * s2).transpose();
}

bool Aligner::align(std::int64_t t_ns, FilterState& x, StateMatrix& P) {
  const AlignConfig& a = cfg_.align;
  const bool gps_fresh = have_gps_ && t_ns - gps_.t_ns <= kFreshFix_ns;
  if (!gps_fresh) {
    if (!a.has_initial_position) return false;
    // No fix: a static start at the configured position, as if from a fix.
    gps_ = GpsSample{};
    gps_.t_ns = t_ns;
    gps_.lat_rad = a.initial_position_deg_deg_m.x() * kDegToRad;
    gps_.lon_rad = a.initial_position_deg_deg_m.y() * kDegToRad;
    gps_.h_m = a.initial_position_deg_deg_m.z();
    gps_.has_velocity = false;
  }
  const Geodetic g{gps_.lat_rad, gps_.lon_rad, gps_.h_m};
  const Eigen::Matrix3d C_n_e = earth::C_n_e(g.lat_rad, g.lon_rad);
  const double speed = gps_.has_velocity ? gps_.v_n_mps.head<2>().norm() : 0.0;

  const bool use_mag = cfg_.mag.mode != MagMode::Off && mag_ref_ != nullptr && n_B_ > 0;
  const bool static_ready = static_since_ns_ >= 0 && n_f_ > 0 &&
                            ns_to_s(last_t_ns_ - static_since_ns_) >= a.static_duration_s && use_mag;
  const bool motion_ready = gps_fresh && gps_.has_velocity && speed >= a.min_speed_mps;
  const bool want_static = a.mode != AlignMode::InMotion;
  const bool want_motion = a.mode != AlignMode::Static;

  Eigen::Matrix3d C_b_n;
  Eigen::Vector3d v_n = Eigen::Vector3d::Zero();
  double rp_sigma = a.roll_pitch_sigma_rad;
  if (want_static && static_ready) {
    const Eigen::Vector3d f = sum_f_ / n_f_;
    const double roll = std::atan2(-f.y(), -f.z());
    const double pitch = std::atan2(f.x(), std::hypot(f.y(), f.z()));
    const double yaw =
        magnetic_heading_rad(sum_B_ / n_B_, roll, pitch, mag_ref_->field_n_nT(g, cfg_.decimal_year));
    C_b_n = euler_to_C_b_n(roll, pitch, yaw);
  } else if (want_motion && motion_ready) {
    // Vehicle x along the track. Roll is unobservable from velocity and pitch
    // only from a measured vertical velocity: the level of the last static
    // window when there was one, else level, with a wider sigma; the
    // accelerometers and GPS settle the rest.
    const double yaw = std::atan2(gps_.v_n_mps.y(), gps_.v_n_mps.x());
    const double pitch = gps_.has_vertical_velocity && !derived_ ? std::atan2(-gps_.v_n_mps.z(), speed) : 0.0;
    C_b_n = euler_to_C_b_n(0.0, pitch, yaw) * cfg_.imu.C_b_v;
    if (have_level_) {
      const Eigen::Vector3d rpy = C_b_n_to_euler(C_b_n);
      C_b_n = euler_to_C_b_n(level_roll_, level_pitch_, rpy.z());
    }
    v_n = gps_.v_n_mps;
    if (derived_) v_n.z() = 0.0;
    if (!have_level_) rp_sigma = std::max(rp_sigma, kInMotionTiltSigma_rad);
  } else {
    return false;
  }

  x = FilterState{};
  const Eigen::Matrix3d C_b_e = C_n_e * C_b_n;
  x.nav.t_ns = t_ns;
  x.nav.q_b_e = Eigen::Quaterniond(C_b_e).normalized();
  x.lever_arm_b_m = cfg_.gps.lever_arm_b_m;
  x.gps_time_offset_s = cfg_.gps.time_offset_s;
  // The fix, valid at IMU time t_fix + time_offset_s, is up to a second old;
  // carry it forward along the GPS velocity.
  const double age = ns_to_s(t_ns - gps_.t_ns) - x.gps_time_offset_s;
  x.nav.r_e_m = earth::geodetic_to_ecef(g) + C_n_e * v_n * age - C_b_e * x.lever_arm_b_m;
  const Eigen::Vector3d a_n = v_n.isZero() ? Eigen::Vector3d::Zero() : a_n_mps2_;
  x.nav.v_e_mps = C_n_e * (v_n + a_n * age);
  if (have_temp_) x.temp_a_C = temp_C_;
  prior_covariance(cfg_, L_, C_n_e, rp_sigma, P);
  if (L_.has(Block::GpsTimeOffset)) correlate_with_time_offset(C_n_e * v_n, C_n_e * a_n, P);
  return true;
}

}  // namespace navd

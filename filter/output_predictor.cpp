#include "filter/output_predictor.h"

#include "filter/rotation.h"

namespace navd {

bool navigation_step(NavState& s, const ImuIncrement& inc, earth::GravityCache& gravity, double max_gap_s) {
  if (inc.dt_s > max_gap_s) {
    s.r_e_m += s.v_e_mps * inc.dt_s;
    return true;
  }
  strapdown_step(s, inc, gravity);
  return false;
}

ImuIncrement imu_increment(const ImuCorrector& imu, const FilterState& x, const ImuSample& prev,
                           const ImuSample& cur) {
  const double dt = ns_to_s(cur.t_ns - prev.t_ns);
  Eigen::Vector3d w0, f0, w1, f1;
  imu.correct(x, prev, dt, w0, f0);
  imu.correct(x, cur, dt, w1, f1);
  const SampleTiming timing = imu.timing();
  if (timing == SampleTiming::MeanAfter) {
    // The interval carries prev's value, held: no coning within it; the
    // sculling of a constant rate and force is the 0.5 dtheta x dv term.
    const double k = cur.increments ? 1.0 : dt;
    return increment_from_deltas(k * w0, k * f0, k * w0, k * f0, dt);
  }
  if (cur.increments) return increment_from_deltas(w0, f0, w1, f1, dt);
  if (timing == SampleTiming::MeanBefore) return increment_from_deltas(w0 * dt, f0 * dt, w1 * dt, f1 * dt, dt);
  return increment_from_rates(w0, f0, w1, f1, dt);
}

OutputPredictor::OutputPredictor(const ImuCorrector& imu, const Eigen::Matrix3d& C_b_v, double max_gap_s)
    : imu_(imu), C_b_v_(C_b_v), max_gap_s_(max_gap_s) {}

void OutputPredictor::observe(const ImuSample& s) {
  newest_ = s;
  have_newest_ = true;
}

void OutputPredictor::advance(const FilterState& x, const ImuSample& delayed_prev,
                              const RingBuffer<ImuSample>& pending, const ImuSample& s, bool corrected) {
  // Where one step would have put the output: the reference of a jump. A copy
  // of the gravity cache, so that the output's own track is not disturbed.
  const bool jumped = corrected && have_out_;
  NavState stepped = out_;
  if (jumped) {
    earth::GravityCache g = gravity_;
    navigation_step(stepped, imu_increment(imu_, x, newest_, s), g, max_gap_s_);
  }
  if (pending.empty()) {
    out_ = x.nav;
  } else if (corrected || !have_out_) {
    carry_through(x, delayed_prev, pending);
  } else {
    navigation_step(out_, imu_increment(imu_, x, newest_, s), gravity_, max_gap_s_);
    out_.t_ns = s.t_ns;
  }
  if (jumped) record_jump(stepped);
  have_out_ = true;
  observe(s);
}

void OutputPredictor::carry_through(const FilterState& x, const ImuSample& delayed_prev,
                                    const RingBuffer<ImuSample>& pending) {
  out_ = x.nav;
  const ImuSample* prev = &delayed_prev;
  for (std::size_t i = 0; i < pending.size(); ++i) {
    navigation_step(out_, imu_increment(imu_, x, *prev, pending[i]), gravity_, max_gap_s_);
    out_.t_ns = pending[i].t_ns;
    prev = &pending[i];
  }
}

void OutputPredictor::record_jump(const NavState& stepped) {
  const Geodetic g = earth::ecef_to_geodetic(out_.r_e_m);
  const Eigen::Matrix3d C_e_n = earth::C_n_e(g.lat_rad, g.lon_rad).transpose();
  const auto yaw = [&](const NavState& n) {
    return C_b_n_to_euler(C_e_n * n.q_b_e.toRotationMatrix() * C_b_v_.transpose()).z();
  };
  jump_.t_ns = out_.t_ns;
  ++jump_.count;
  jump_.dr_n_m = C_e_n * (out_.r_e_m - stepped.r_e_m);
  jump_.dv_n_mps = C_e_n * (out_.v_e_mps - stepped.v_e_mps);
  jump_.dyaw_rad = std::remainder(yaw(out_) - yaw(stepped), 2.0 * M_PI);
}

}  // namespace navd

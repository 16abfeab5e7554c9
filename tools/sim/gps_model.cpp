#include "tools/sim/gps_model.h"

#include "filter/earth.h"

namespace navd::sim {
namespace {
enum Stream : std::uint32_t { kGpsStream = 2 };
}  // namespace

GpsModel::GpsModel(const GpsLevels& levels, bool perfect, std::uint64_t seed,
                   const ReceiverLevels& receiver, const ReceiverEvents* events)
    : levels_(levels), noise_(!perfect), normal_(seed, kGpsStream), receiver_(receiver), events_(events) {}

GpsSample GpsModel::sample(const TruthState& truth) {
  const Eigen::Vector3d l_b = levels_.lever_arm_b_m;
  const Eigen::Vector3d r_a = truth.r_e_m + truth.C_b_e * l_b;
  const Eigen::Vector3d v_a = truth.v_e_mps + truth.C_b_e * truth.w_eb_b_radps.cross(l_b);
  const Geodetic g_true = earth::ecef_to_geodetic(r_a);
  const Eigen::Matrix3d C_n_e = earth::C_n_e(g_true.lat_rad, g_true.lon_rad);

  Eigen::Vector3d sigma_r(levels_.sigma_horizontal_m, levels_.sigma_horizontal_m,
                          levels_.sigma_vertical_m);
  Eigen::Vector3d reported_r = sigma_r;
  double sigma_v = levels_.sigma_velocity_mps, reported_v = sigma_v;
  int fix = levels_.fix;
  if (events_) {
    sigma_r *= events_->sigma_factor;
    if (const FixSpan* f = events_->fix_at(truth.t_s)) {
      const double h = receiver_.sigma_horizontal_m[f->state] * events_->sigma_factor;
      const double rep = receiver_.reported_horizontal_m[f->state];
      sigma_r = Eigen::Vector3d(h, h, 2.0 * h);
      reported_r = Eigen::Vector3d(rep, rep, 2.0 * rep);
      fix = fix_code(f->state);
    }
    if (receiver_.reported_velocity_mps > 0.0) reported_v = receiver_.reported_velocity_mps;
  }
  Eigen::Vector3d dr_n = Eigen::Vector3d::Zero(), dv_n = Eigen::Vector3d::Zero();
  if (noise_) {
    for (int i = 0; i < 3; ++i) dr_n(i) = normal_(sigma_r(i));
    dv_n = normal_.vector3(sigma_v);
    if (events_) dr_n += events_->multipath_at(truth.t_s);
  }
  const Geodetic g = earth::ecef_to_geodetic(r_a + C_n_e * dr_n);

  GpsSample s;
  s.t_ns = s_to_ns(truth.t_s);
  s.t_rx_ns = s.t_ns + s_to_ns(levels_.latency_s);
  s.lat_rad = g.lat_rad;
  s.lon_rad = g.lon_rad;
  s.h_m = g.h_m;
  s.v_n_mps = C_n_e.transpose() * v_a + dv_n;
  s.sigma_r_n_m = reported_r;
  s.sigma_v_mps = reported_v;
  s.has_velocity = true;
  s.fix = static_cast<GpsFix>(fix);
  return s;
}

}  // namespace navd::sim

#include "tools/sim/mag_model.h"

#include <utility>

#include "filter/earth.h"

namespace navd::sim {
namespace {
enum Stream : std::uint32_t { kMagStream = 3 };
}  // namespace

MagModel::MagModel(const MagLevels& levels, bool perfect, MagneticReference reference,
                   double decimal_year, std::uint64_t seed)
    : levels_(levels),
      reference_(std::move(reference)),
      decimal_year_(decimal_year),
      normal_(seed, kMagStream) {
  if (perfect) {
    levels_.soft_iron.setIdentity();
    levels_.hard_iron_nT.setZero();
    levels_.noise_nT = levels_.model_error_nT = 0.0;
  }
  model_error_n_nT_ = normal_.vector3(levels_.model_error_nT);
}

Eigen::Vector3d MagModel::true_field_n_nT(const Geodetic& g) const {
  return reference_.field_n_nT(g, decimal_year_) + model_error_n_nT_;
}

MagSample MagModel::sample(const TruthState& truth) {
  const Geodetic g = earth::ecef_to_geodetic(truth.r_e_m);
  const Eigen::Matrix3d C_n_e = earth::C_n_e(g.lat_rad, g.lon_rad);
  const Eigen::Vector3d B_b = truth.C_b_e.transpose() * C_n_e * true_field_n_nT(g);
  const Eigen::Vector3d B_m = levels_.C_m_b.transpose() * B_b;
  MagSample s;
  s.t_ns = s_to_ns(truth.t_s);
  s.B_m_nT = levels_.soft_iron * B_m + levels_.hard_iron_nT + normal_.vector3(levels_.noise_nT);
  return s;
}

}  // namespace navd::sim

#include "bench/filter_fixture.h"

#include <stdexcept>

#include "core/units.h"
#include "filter/earth.h"
#include "filter/rotation.h"

namespace navd::bench {
namespace {

// Initial one-sigma of each block (one value for all its elements).
double initial_sigma(const FilterConfig& c, Block b) {
  switch (b) {
    case Block::Pos: return 0.05;
    case Block::Vel: return 0.02;
    case Block::Att: return 0.2 * kDegToRad;
    case Block::AccelBias: return c.imu.accel_bias_sigma_mps2;
    case Block::GyroBias: return c.imu.gyro_bias_sigma_radps;
    case Block::AccelScale: return c.imu.accel_scale_sigma;
    case Block::AccelNonorth: return c.imu.accel_nonorth_sigma;
    case Block::GyroScale: return c.imu.gyro_scale_sigma;
    case Block::GyroMisalign: return c.imu.gyro_misalign_sigma;
    case Block::AccelTemp: return c.imu.temp_initial_sigma_C;
    case Block::MagBias: return c.mag.bias_sigma_nT;
    case Block::LeverArm: return c.gps.lever_arm_sigma_m;
    case Block::GpsTimeOffset: return c.gps.time_offset_sigma_s;
    case Block::Mount: return c.imu.mount_sigma_rad;
    case Block::Count: break;
  }
  return 0.0;
}

}  // namespace

FilterConfig config_with_states(int n) {
  FilterConfig c;
  StateSelection& s = c.states;
  if (n >= 18) {
    s.accel_temp = true;
    // The thermal scenario's coefficients (tools/sim/scenarios/thermal.toml).
    c.imu.thermal.order = 3;
    c.imu.thermal.c << 4.0e-4, -4.0e-6, 3.0e-8,
                       -3.0e-4, 3.0e-6, -2.0e-8,
                       5.0e-4, -5.0e-6, 4.0e-8;
  }
  if (n >= 21) s.accel_scale = true;
  if (n == 40)
    s.accel_nonorth = s.gyro_scale = s.gyro_misalign = s.mag_bias = s.lever_arm = s.gps_time_offset = true;
  if (StateLayout(s).n() != n) throw std::invalid_argument("config_with_states: no state set of that size");
  return c;
}

FilterFixture::FilterFixture(const FilterConfig& c)
    : cfg(c), L(c.states), imu(c.imu, L), prop(c, L), dt_s(1.0 / c.imu.rate_hz) {
  const Geodetic site{52.0 * kDegToRad, 4.37 * kDegToRad, 45.0};
  const Eigen::Matrix3d C_n_e = earth::C_n_e(site.lat_rad, site.lon_rad);
  const double yaw = 30.0 * kDegToRad;
  x.nav.r_e_m = earth::geodetic_to_ecef(site);
  x.nav.v_e_mps = C_n_e * Eigen::Vector3d(10.0 * std::cos(yaw), 10.0 * std::sin(yaw), 0.0);
  x.nav.q_b_e = Eigen::Quaterniond(C_n_e * euler_to_C_b_n(0.5 * kDegToRad, -1.0 * kDegToRad, yaw));
  x.imu.b_a_mps2 = Eigen::Vector3d(2e-3, -1e-3, 5e-3);
  x.imu.b_g_radps = Eigen::Vector3d(1.0, -0.5, 0.8) * (kDegToRad / 3600.0);
  x.imu.s_a = Eigen::Vector3d(50e-6, -30e-6, 20e-6);
  x.temp_a_C = Eigen::Vector3d(25.0, 25.5, 24.8);
  x.lever_arm_b_m = Eigen::Vector3d(0.5, 0.0, -1.5);  // the van's GPS antenna

  prev.t_ns = 100'000'000'000;
  prev.w_ib_b_radps = Eigen::Vector3d(0.001, -0.002, 0.05);
  prev.f_b_mps2 = Eigen::Vector3d(0.3, 0.5, -9.81);
  prev.has_temperature = L.has(Block::AccelTemp);
  prev.temp_a_C = x.temp_a_C;
  cur = prev;
  cur.t_ns += s_to_ns(dt_s);
  cur.w_ib_b_radps += Eigen::Vector3d(0.0005, 0.0003, -0.001);
  cur.f_b_mps2 += Eigen::Vector3d(0.01, -0.02, 0.005);
  x.nav.t_ns = prev.t_ns;

  StateVector sigma(L.n());
  for (int b = 0; b < kBlockCount; ++b)
    if (L.has(static_cast<Block>(b)))
      sigma.segment(L.at(static_cast<Block>(b)), block_size(static_cast<Block>(b)))
          .setConstant(initial_sigma(cfg, static_cast<Block>(b)));
  P = sigma.cwiseAbs2().asDiagonal();
  // Fill in the correlations (the state itself stays where it is).
  for (int i = 0; i < 2000; ++i) {
    FilterState xs = x;
    predict(xs, P);
  }
}

void FilterFixture::predict(FilterState& xs, StateMatrix& Ps) const {
  Eigen::Vector3d w0, f0, w1, f1;
  imu.correct(xs, prev, dt_s, w0, f0);
  imu.correct(xs, cur, dt_s, w1, f1);
  const ImuIncrement inc = increment_from_rates(w0, f0, w1, f1, dt_s);
  prop.propagate(Ps, xs, inc.dv_b_mps / dt_s, inc.dphi_b_rad / dt_s, dt_s, imu);
  strapdown_step(xs.nav, inc);
}

}  // namespace navd::bench

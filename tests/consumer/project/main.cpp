// Aligns navd's filter on a minute of a level IMU at rest facing north, GPS
// fixes and a magnetometer in a fixed field, and prints the solution's
// position: the filter works from the install tree, with no file to read.
#include <cstdio>

#include "core/units.h"
#include "filter/magnetic_field.h"
#include "filter/navigator.h"

int main() {
  navd::FilterConfig cfg;
  const Eigen::Vector3d B_n_nT(18000.0, 0.0, 45000.0);
  const navd::MagneticReference field(B_n_nT);
  navd::Navigator nav(cfg, &field);
  const navd::Geodetic site{52.0 * navd::kDegToRad, 4.37 * navd::kDegToRad, 45.0};
  for (int k = 0; k <= 60 * 200; ++k) {
    navd::ImuSample s;
    s.t_ns = k * 5'000'000LL;
    s.f_b_mps2 = {0.0, 0.0, -navd::kG0_mps2};
    if (k % 20 == 0) {
      navd::GpsSample g;
      g.t_ns = g.t_rx_ns = s.t_ns;
      g.lat_rad = site.lat_rad;
      g.lon_rad = site.lon_rad;
      g.h_m = site.h_m;
      g.v_n_mps.setZero();
      nav.push_gps(g);
    }
    if (k % 4 == 0) nav.push_mag({s.t_ns, B_n_nT});
    nav.push_imu(s);
  }
  navd::Solution sol;
  if (!nav.solution(sol)) {
    std::puts("not aligned");
    return 1;
  }
  std::printf("aligned: lat %.6f lon %.6f deg\n", sol.position.lat_rad * navd::kRadToDeg,
              sol.position.lon_rad * navd::kRadToDeg);
  return 0;
}

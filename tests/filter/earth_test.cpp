#include "filter/earth.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "filter_fixtures.h"

namespace navd {
namespace {


std::vector<Geodetic> test_points() {
  std::vector<Geodetic> pts;
  for (double lat :
       {-90.0, -89.999, -67.3, -45.0, -12.5, 0.0, 0.001, 23.4, 52.0116, 78.9, 89.9999, 90.0})
    for (double lon : {-180.0, -135.0, -0.5, 0.0, 4.3571, 90.0, 179.999})
      for (double h : {-1000.0, 0.0, 45.0, 8848.0, 35786e3 / 100.0, 1e6})
        pts.push_back({lat * kDegToRad, lon * kDegToRad, h});
  return pts;
}

TEST(Earth, GeodeticEcefRoundTripAtPolesEquatorAndHeights) {
  double worst_m = 0.0, worst_rad = 0.0;
  for (const Geodetic& g : test_points()) {
    const Eigen::Vector3d r = earth::geodetic_to_ecef(g);
    const Geodetic b = earth::ecef_to_geodetic(r);
    const Eigen::Vector3d r2 = earth::geodetic_to_ecef(b);
    worst_m = std::max({worst_m, (r2 - r).norm(), std::fabs(b.h_m - g.h_m)});
    EXPECT_LT((r2 - r).norm(), 5e-9) << g.lat_rad / kDegToRad << " " << g.lon_rad / kDegToRad << " " << g.h_m;
    EXPECT_NEAR(b.h_m, g.h_m, 5e-9);
    EXPECT_NEAR(b.lat_rad, g.lat_rad, 1e-12);
    worst_rad = std::max(worst_rad, std::fabs(b.lat_rad - g.lat_rad));
    if (std::fabs(g.lat_rad) < 89.9 * kDegToRad) {  // longitude is arbitrary at the poles
      EXPECT_NEAR(wrap_pi(b.lon_rad - g.lon_rad), 0.0, 1e-12);
      worst_rad = std::max(worst_rad, std::fabs(wrap_pi(b.lon_rad - g.lon_rad)));
    }
  }
  std::printf("[ geodetic round trip ] worst %.2e m, %.2e rad\n", worst_m, worst_rad);
}

TEST(Earth, GeodeticToEcefMatchesClosedFormWgs84) {
  const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f);
  for (const Geodetic& g : test_points()) {
    const double N = a / std::sqrt(1.0 - e2 * std::sin(g.lat_rad) * std::sin(g.lat_rad));
    const Eigen::Vector3d ref((N + g.h_m) * std::cos(g.lat_rad) * std::cos(g.lon_rad),
                              (N + g.h_m) * std::cos(g.lat_rad) * std::sin(g.lon_rad),
                              (N * (1.0 - e2) + g.h_m) * std::sin(g.lat_rad));
    EXPECT_LT((earth::geodetic_to_ecef(g) - ref).norm(), 1e-8);
  }
}

// The columns of C_n_e are north, east and down: north and east along the
// derivatives of the ECEF position with respect to latitude and longitude,
// down against the derivative with respect to height (the ellipsoid normal).
TEST(Earth, CneIsOrthonormalWithColumnsNorthEastDown) {
  for (const Geodetic& g : test_points()) {
    if (std::fabs(g.lat_rad) > 89.99 * kDegToRad) continue;  // east is undefined at the poles
    const Eigen::Matrix3d C = earth::C_n_e(g.lat_rad, g.lon_rad);
    EXPECT_LT((C.transpose() * C - Eigen::Matrix3d::Identity()).norm(), 1e-15 * 4);
    EXPECT_NEAR(C.determinant(), 1.0, 1e-15 * 4);
    const double h = 1e-6;
    const auto d = [&](double dlat, double dlon, double dh) {
      const Eigen::Vector3d p =
          earth::geodetic_to_ecef({g.lat_rad + dlat, g.lon_rad + dlon, g.h_m + dh});
      const Eigen::Vector3d m =
          earth::geodetic_to_ecef({g.lat_rad - dlat, g.lon_rad - dlon, g.h_m - dh});
      return Eigen::Vector3d((p - m).normalized());
    };
    EXPECT_LT((C.col(0) - d(h, 0, 0)).norm(), 1e-8) << g.lat_rad / kDegToRad << " " << g.lon_rad / kDegToRad;
    EXPECT_LT((C.col(1) - d(0, h, 0)).norm(), 1e-8) << g.lat_rad / kDegToRad << " " << g.lon_rad / kDegToRad;
    EXPECT_LT((C.col(2) + d(0, 0, 1.0)).norm(), 1e-8)
        << g.lat_rad / kDegToRad << " " << g.lon_rad / kDegToRad;
  }
}

TEST(Earth, NormalGravityOnTheEllipsoidMatchesWgs84AtEquatorAndPole) {
  const Eigen::Vector3d g_eq = earth::gravity_e(earth::geodetic_to_ecef({0.0, 0.3, 0.0}));
  EXPECT_NEAR(g_eq.norm(), 9.7803253359, 1e-9);
  const Eigen::Vector3d down_eq = earth::C_n_e(0.0, 0.3).col(2);
  EXPECT_LT((g_eq.normalized() - down_eq).norm(), 1e-12);  // perpendicular to the ellipsoid

  const Eigen::Vector3d g_pole = earth::gravity_e(earth::geodetic_to_ecef({M_PI / 2, 0.0, 0.0}));
  EXPECT_NEAR(g_pole.norm(), 9.8321849378, 1e-9);
  EXPECT_LT((g_pole.normalized() - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);

  // Off the ellipsoid gravity is no longer along the geodetic normal and
  // weakens with height by about 3.086e-6 s^-2 (free-air gradient).
  const Eigen::Vector3d g_h = earth::gravity_e(earth::geodetic_to_ecef({0.0, 0.3, 1000.0}));
  EXPECT_NEAR(g_eq.norm() - g_h.norm(), 3.086e-3, 2e-5);
}

// The gradient leaves out J2: measured 3.4e-3 relative at the equator to
// 6.6e-3 at the poles on the ellipsoid (less with height).
TEST(Earth, GravityGradientMatchesNumericalDerivativeOfGravity) {
  double worst = 0.0;
  for (const Geodetic& g : test_points()) {
    const Eigen::Vector3d r = earth::geodetic_to_ecef(g);
    Eigen::Matrix3d Gn;
    const double h = 10.0;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(j);
      Gn.col(j) = (earth::gravity_e(r + e) - earth::gravity_e(r - e)) / (2.0 * h);
    }
    const double rel = (earth::gravity_gradient_e(r) - Gn).norm() / Gn.norm();
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 7.5e-3) << g.lat_rad / kDegToRad << " " << g.lon_rad / kDegToRad << " " << g.h_m;
  }
  std::printf("[ gravity gradient ] worst relative error %.2e\n", worst);
}

}  // namespace
}  // namespace navd

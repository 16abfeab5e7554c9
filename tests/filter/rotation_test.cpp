#include "filter/rotation.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "filter/filter_state.h"
#include "filter_fixtures.h"

namespace navd {
namespace {

using test::angle_between;

std::vector<Eigen::Vector3d> random_axes(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < count; ++i)
    axes.push_back(Eigen::Vector3d(n01(rng), n01(rng), n01(rng)).normalized());
  return axes;
}

TEST(Rotation, QuatLogInvertsQuatExpFromTinyAnglesToNearlyPi) {
  const double angles[] = {1e-12, 3e-9, 1e-8, 5e-5, 1e-4, 2e-4, 0.1, 1.0, 2.5, 3.0, M_PI - 1e-6};
  for (const Eigen::Vector3d& axis : random_axes(20, 7)) {
    for (double a : angles) {
      const Eigen::Vector3d phi = a * axis;
      const Eigen::Vector3d back = quat_log(quat_exp(phi));
      EXPECT_LT((back - phi).norm(), 1e-15 + 1e-14 * a) << "angle " << a;
      EXPECT_NEAR(quat_exp(phi).norm(), 1.0, 1e-15) << "angle " << a;
    }
  }
}

TEST(Rotation, QuatLogAtPiGivesTheSameRotation) {
  for (const Eigen::Vector3d& axis : random_axes(10, 8)) {
    const Eigen::Vector3d phi = M_PI * axis;
    const Eigen::Vector3d back = quat_log(quat_exp(phi));
    EXPECT_NEAR(back.norm(), M_PI, 1e-14);
    EXPECT_LT((rot_exp(back) - rot_exp(phi)).norm(), 1e-14);
  }
}

TEST(Rotation, QuatExpInvertsQuatLogForAnyUnitQuaternionUpToSign) {
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n01;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(n01(rng), n01(rng), n01(rng), n01(rng)).normalized();
    const Eigen::Vector3d phi = quat_log(q);
    EXPECT_LE(phi.norm(), M_PI + 1e-15);
    const double d = std::min((quat_exp(phi).coeffs() - q.coeffs()).norm(),
                              (quat_exp(phi).coeffs() + q.coeffs()).norm());
    EXPECT_LT(d, 1e-15 * 4);
  }
}

TEST(Rotation, RotExpEqualsEigenAngleAxis) {
  for (const Eigen::Vector3d& axis : random_axes(20, 10)) {
    for (double a : {1e-9, 1e-5, 1e-4, 0.3, 1.7, 3.1}) {
      const Eigen::Matrix3d ref = Eigen::AngleAxisd(a, axis).toRotationMatrix();
      EXPECT_LT((rot_exp(a * axis) - ref).norm(), 1e-15 * 4) << "angle " << a;
      EXPECT_LT((rot_log(ref) - a * axis).norm(), 1e-14) << "angle " << a;
    }
  }
}

TEST(Rotation, RotExpOfSkewAxisRotatesAboutThatAxisRightHanded) {
  // 90 deg about z takes x to y.
  const Eigen::Vector3d y = rot_exp(Eigen::Vector3d(0, 0, M_PI / 2)) * Eigen::Vector3d::UnitX();
  EXPECT_LT((y - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  const Eigen::Vector3d a(1, 2, 3), b(-4, 0.5, 2);
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), 1e-15);
}

TEST(Rotation, EulerAnglesRoundTripOverAGrid) {
  int checked = 0;
  for (double roll = -179.0; roll <= 180.0; roll += 11.0)
    for (double pitch = -89.0; pitch <= 89.0; pitch += 8.9)
      for (double yaw = -179.5; yaw <= 180.0; yaw += 13.0) {
        const Eigen::Matrix3d C = euler_to_C_b_n(roll * kDegToRad, pitch * kDegToRad, yaw * kDegToRad);
        const Eigen::Vector3d e = C_b_n_to_euler(C);
        EXPECT_NEAR(wrap_pi(e.x() - roll * kDegToRad), 0.0, 1e-12) << roll << " " << pitch << " " << yaw;
        EXPECT_NEAR(e.y(), pitch * kDegToRad, 1e-12) << roll << " " << pitch << " " << yaw;
        EXPECT_NEAR(wrap_pi(e.z() - yaw * kDegToRad), 0.0, 1e-12) << roll << " " << pitch << " " << yaw;
        ++checked;
      }
  EXPECT_GT(checked, 5000);
}

TEST(Rotation, EulerAnglesFollowTheZYXConvention) {
  // A pure yaw of 90 deg takes body x (forward) to east.
  const Eigen::Matrix3d C = euler_to_C_b_n(0.0, 0.0, 90.0 * kDegToRad);
  EXPECT_LT((C * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  // Positive pitch raises the nose: forward gets a negative down component.
  const Eigen::Matrix3d P = euler_to_C_b_n(0.0, 10.0 * kDegToRad, 0.0);
  EXPECT_NEAR((P * Eigen::Vector3d::UnitX()).z(), -std::sin(10.0 * kDegToRad), 1e-15);
  // Positive roll lowers the right wing: body y gets a positive down component.
  const Eigen::Matrix3d R = euler_to_C_b_n(10.0 * kDegToRad, 0.0, 0.0);
  EXPECT_NEAR((R * Eigen::Vector3d::UnitY()).z(), std::sin(10.0 * kDegToRad), 1e-15);
}

TEST(Rotation, WrapPiMapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_pi(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_pi(-M_PI), M_PI);
  EXPECT_NEAR(wrap_pi(3.0 * M_PI + 0.25), -M_PI + 0.25, 1e-14);
  EXPECT_NEAR(wrap_pi(-0.5), -0.5, 0.0);
}

// Exp(phi + e) ~= Exp(J_l(phi) e) Exp(phi): J_l's columns are the central
// differences of Log(Exp(phi + h e_j) Exp(phi)^T) / h.
TEST(Rotation, So3LeftJacobianMatchesNumericalDerivativeOfExp) {
  double worst = 0.0;
  for (const Eigen::Vector3d& axis : random_axes(10, 11)) {
    for (double a : {0.0, 1e-8, 5e-7, 2e-6, 1e-3, 0.5, 1.5, 2.8}) {
      const Eigen::Vector3d phi = a * axis;
      const Eigen::Matrix3d C = rot_exp(phi);
      Eigen::Matrix3d Jn;
      const double h = 1e-6;
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(j);
        Jn.col(j) = (rot_log(rot_exp(phi + e) * C.transpose()) -
                     rot_log(rot_exp(phi - e) * C.transpose())) /
                    (2.0 * h);
      }
      const double err = (so3_left_jacobian(phi) - Jn).cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-9) << "angle " << a;
    }
  }
  std::printf("[ so3_left_jacobian ] worst abs error %.2e\n", worst);
}

}  // namespace
}  // namespace navd

#include "runtime/magnetic_setup.h"

#include "core/units.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace navd {
namespace {

const std::string kShippedDir = NAVD_SOURCE_DIR "/data/magnetic";

struct WmmTestValue {
  double year, h_km, lat_deg, lon_deg, X, Y, Z, decl_deg;
};

std::vector<WmmTestValue> read_test_values() {
  std::ifstream in(NAVD_TEST_DATA_DIR "/wmm2025_test_values.csv");
  EXPECT_TRUE(in) << "cannot open wmm2025_test_values.csv";
  std::vector<WmmTestValue> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    WmmTestValue v;
    char c1, c2, c3, c4, c5, c6, c7;
    s >> v.year >> c1 >> v.h_km >> c2 >> v.lat_deg >> c3 >> v.lon_deg >> c4 >> v.X >> c5 >> v.Y >>
        c6 >> v.Z >> c7 >> v.decl_deg;
    EXPECT_FALSE(s.fail()) << "bad row: " << line;
    rows.push_back(v);
  }
  return rows;
}

Geodetic at(const WmmTestValue& v) { return {v.lat_deg * kDegToRad, v.lon_deg * kDegToRad, v.h_km * 1000.0}; }

TEST(MagneticReference, ReproducesNoaaWmm2025TestValues) {
  const MagneticReference ref = runtime::load_magnetic_model("wmm2025", kShippedDir);
  const std::vector<WmmTestValue> rows = read_test_values();
  ASSERT_EQ(rows.size(), 12u);
  Eigen::Vector3d max_err = Eigen::Vector3d::Zero();
  double max_decl_err_deg = 0.0;
  for (const WmmTestValue& v : rows) {
    const Eigen::Vector3d B = ref.field_n_nT(at(v), v.year);
    const Eigen::Vector3d err = (B - Eigen::Vector3d(v.X, v.Y, v.Z)).cwiseAbs();
    const double decl_err_deg = std::abs(ref.declination_rad(at(v), v.year) / kDegToRad - v.decl_deg);
    EXPECT_LT(err.maxCoeff(), 0.15) << "year " << v.year << " h " << v.h_km << " km lat "
                                    << v.lat_deg << " lon " << v.lon_deg << ": " << B.transpose();
    EXPECT_LT(decl_err_deg, 0.01) << "lat " << v.lat_deg << " lon " << v.lon_deg;
    EXPECT_TRUE(ref.in_range(at(v), v.year));
    max_err = max_err.cwiseMax(err);
    max_decl_err_deg = std::max(max_decl_err_deg, decl_err_deg);
  }
  std::cout << "max |error| X " << max_err.x() << " nT, Y " << max_err.y() << " nT, Z "
            << max_err.z() << " nT, declination " << max_decl_err_deg << " deg\n";
}

TEST(MagneticReference, DipIsTheAngleOfTheFieldBelowHorizontal) {
  const MagneticReference ref = runtime::load_magnetic_model("wmm2025", kShippedDir);
  for (const WmmTestValue& v : read_test_values()) {
    const double expected = std::atan2(v.Z, std::hypot(v.X, v.Y));
    EXPECT_NEAR(ref.dip_rad(at(v), v.year), expected, 1e-5) << "lat " << v.lat_deg;
  }
  EXPECT_NEAR(dip_rad({0.0, 0.0, 1.0}), M_PI / 2, 1e-15);
  EXPECT_NEAR(dip_rad({1.0, 0.0, -1.0}), -M_PI / 4, 1e-15);
  EXPECT_NEAR(declination_rad({1.0, -1.0, 5.0}), -M_PI / 4, 1e-15);
}

// ctest gives every test NAVD_DATA_DIR = the build tree's share/navd, which
// holds a copy of the shipped models, as an installed navd's prefix does.
TEST(MagneticReference, DefaultSearchFindsTheShippedModelThroughNavdDataDir) {
  ASSERT_NE(std::getenv("NAVD_DATA_DIR"), nullptr);
  const MagneticReference ref = runtime::load_magnetic_model("wmm2025");
  EXPECT_FALSE(ref.is_fixed());
  EXPECT_THAT(ref.model_file(), testing::EndsWith("wmm2025.wmm"));
  EXPECT_DOUBLE_EQ(ref.min_year(), 2025.0);
  EXPECT_DOUBLE_EQ(ref.max_year(), 2030.0);
}

TEST(MagneticReference, ValidityRangeIsReported) {
  const MagneticReference ref = runtime::load_magnetic_model("wmm2025", kShippedDir);
  const Geodetic g{45.0 * kDegToRad, 10.0 * kDegToRad, 100.0};
  EXPECT_TRUE(ref.in_range(g, 2025.0));
  EXPECT_TRUE(ref.in_range(g, 2030.0));
  EXPECT_FALSE(ref.in_range(g, 2024.99));
  EXPECT_FALSE(ref.in_range(g, 2030.01));
  EXPECT_FALSE(ref.in_range({g.lat_rad, g.lon_rad, 900e3}, 2026.0));
  EXPECT_FALSE(ref.in_range({g.lat_rad, g.lon_rad, -2000.0}, 2026.0));
  // Out of range is the caller's decision: the query still answers.
  EXPECT_TRUE(ref.field_n_nT(g, 2031.0).allFinite());
}

TEST(MagneticReference, FromConfigRejectsADateOutsideTheModel) {
  FilterConfig cfg;
  cfg.mag_model_dir = kShippedDir;
  EXPECT_NO_THROW(runtime::magnetic_reference(cfg));
  cfg.decimal_year = 2031.5;
  try {
    runtime::magnetic_reference(cfg);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("2031.5"));
    EXPECT_THAT(e.what(), testing::HasSubstr("wmm2025"));
  }
}

TEST(MagneticReference, FixedFieldIsTheSameEverywhere) {
  const Eigen::Vector3d B_n(20000.0, -1500.0, 43000.0);
  FilterConfig cfg;
  cfg.mag_fixed_field = true;
  cfg.mag_fixed_field_n_nT = B_n;
  cfg.mag_model_name = "not_loaded_when_fixed";
  cfg.decimal_year = 1900.0;  // irrelevant to a fixed field
  const MagneticReference ref = runtime::magnetic_reference(cfg);
  EXPECT_TRUE(ref.is_fixed());
  EXPECT_EQ(ref.model_file(), "");
  for (const Geodetic& g : {Geodetic{0.1, 0.2, 0.0}, Geodetic{-1.0, 3.0, 5000.0}}) {
    EXPECT_EQ(ref.field_n_nT(g, 2026.0), B_n);
    EXPECT_TRUE(ref.in_range(g, 1800.0));
    const Eigen::Vector3d B_e = earth::C_n_e(g.lat_rad, g.lon_rad) * B_n;
    EXPECT_TRUE(ref.field_e_nT(g, 2026.0).isApprox(B_e, 1e-15));
  }
  EXPECT_NEAR(ref.declination_rad({}, 0.0), std::atan2(-1500.0, 20000.0), 1e-15);
  EXPECT_THROW(MagneticReference(Eigen::Vector3d::Zero()), std::runtime_error);
  EXPECT_THROW(MagneticReference(Eigen::Vector3d(NAN, 0.0, 1.0)), std::runtime_error);
}

TEST(MagneticReference, MissingModelNamesTheModelAndEveryDirectoryTried) {
  const std::vector<std::string> dirs = runtime::magnetic_model_dirs("");
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], std::string(std::getenv("NAVD_DATA_DIR")) + "/magnetic");
  EXPECT_THAT(dirs, testing::Contains(NAVD_MAGNETIC_DIR_INSTALL));
  // An installed binary never looks into the source tree.
  EXPECT_THAT(dirs, testing::Not(testing::Contains(kShippedDir)));
  try {
    MagneticReference ref = runtime::load_magnetic_model("igrf99");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("\"igrf99\""));
    for (const std::string& d : dirs) EXPECT_THAT(e.what(), testing::HasSubstr(d));
  }
  try {
    MagneticReference ref = runtime::load_magnetic_model("wmm2025", "/nonexistent/models");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("/nonexistent/models"));
    EXPECT_THAT(e.what(), testing::Not(testing::HasSubstr(NAVD_MAGNETIC_DIR_INSTALL)));
  }
}

TEST(MagneticReference, EcefFieldIsTheNedFieldRotated) {
  const MagneticReference ref = runtime::load_magnetic_model("wmm2025", kShippedDir);
  for (const Geodetic& g : {Geodetic{52.0 * kDegToRad, 4.0 * kDegToRad, 10.0},
                            Geodetic{-33.9 * kDegToRad, 151.2 * kDegToRad, 50.0},
                            Geodetic{0.0, -120.0 * kDegToRad, 3000.0}}) {
    const Eigen::Vector3d B_n = ref.field_n_nT(g, 2027.0);
    const Eigen::Vector3d B_e = ref.field_e_nT(g, 2027.0);
    EXPECT_TRUE(B_e.isApprox(earth::C_n_e(g.lat_rad, g.lon_rad) * B_n, 1e-14));
    // Independently of C_n_e: project on the local north and down unit vectors.
    const double sl = std::sin(g.lat_rad), cl = std::cos(g.lat_rad);
    const double so = std::sin(g.lon_rad), co = std::cos(g.lon_rad);
    const Eigen::Vector3d north(-sl * co, -sl * so, cl), down(-cl * co, -cl * so, -sl);
    EXPECT_NEAR(B_e.dot(north), B_n.x(), 1e-8);
    EXPECT_NEAR(B_e.dot(down), B_n.z(), 1e-8);
    EXPECT_NEAR(B_e.norm(), B_n.norm(), 1e-8);
  }
}

}  // namespace
}  // namespace navd

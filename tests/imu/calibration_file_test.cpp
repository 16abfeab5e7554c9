#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "drivers/imu/calibration_file.h"
#include "imu_fixtures.h"

namespace navd::drv {
namespace {

std::string written(const ImuCalibration& c) {
  std::ostringstream s;
  write_calibration(c, s);
  return s.str();
}

void expect_same_fits(const std::array<AxisFit, 3>& a, const std::array<AxisFit, 3>& b) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a[i].c, b[i].c);
    EXPECT_EQ(a[i].covariance, b[i].covariance);
  }
}

TEST(CalibrationFile, WriteThenReadGivesItBackExactly) {
  ImuCalibration c = test::test_calibration();
  c.accel[1].c[4] = 1.0 / 3.0;  // needs all 17 digits
  c.device_model = "card \"A\" \\ 2";
  const ImuCalibration r = parse_calibration(written(c), "rt.toml");
  EXPECT_EQ(r.serial, c.serial);
  EXPECT_EQ(r.device_model, c.device_model);
  EXPECT_EQ(r.date, c.date);
  ASSERT_TRUE(r.has_paper && r.has_manufacturer);
  expect_same_fits(r.accel, c.accel);
  expect_same_fits(r.gyro, c.gyro);
  expect_same_fits(r.accel_mfr, c.accel_mfr);
  expect_same_fits(r.gyro_mfr, c.gyro_mfr);
  EXPECT_EQ(r.kappa, c.kappa);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(r.accel_temp[i].offset_C, c.accel_temp[i].offset_C);
    EXPECT_EQ(r.gyro_temp[i].scale_C_per_V, c.gyro_temp[i].scale_C_per_V);
  }
  EXPECT_EQ(r.accel_thermal.order, 3);
  EXPECT_EQ(r.gyro_thermal.order, 1);
  EXPECT_EQ(r.accel_thermal.c, c.accel_thermal.c);
  EXPECT_EQ(r.gyro_thermal.c, c.gyro_thermal.c);
  EXPECT_EQ(r.accel_thermal.T_ref_C, c.accel_thermal.T_ref_C);
}

TEST(CalibrationFile, RoundTripThroughAFile) {
  const std::string path = std::string(NAVD_BINARY_DIR) + "/imu_cal_roundtrip.toml";
  write_calibration_file(test::test_calibration(), path);
  EXPECT_EQ(read_calibration(path).accel[2].c, test::test_calibration().accel[2].c);
}

const char* kMinimal = R"(format = 1
serial = 7
[manufacturer.accel.x]
coeff = [0.0, 9.81]
sigma = [0.01, 0.001]
[manufacturer.accel.y]
coeff = [0.0, 9.81]
sigma = [0.01, 0.001]
[manufacturer.accel.z]
coeff = [0.0, 9.81]
sigma = [0.01, 0.001]
[manufacturer.gyro.x]
coeff = [0, 1]
sigma = [0.01, 0.001]
[manufacturer.gyro.y]
coeff = [0, 1]
sigma = [0.01, 0.001]
[manufacturer.gyro.z]
coeff = [0, 1]
sigma = [0.01, 0.001]
)";

TEST(CalibrationFile, SigmasGiveADiagonalCovariance) {
  const ImuCalibration c = parse_calibration(kMinimal, "min.toml");
  EXPECT_EQ(c.serial, 7u);
  EXPECT_FALSE(c.has_paper);
  EXPECT_DOUBLE_EQ(c.accel_mfr[0].covariance(1, 1), 1e-6);
  EXPECT_EQ(c.accel_mfr[0].covariance(0, 1), 0.0);
  EXPECT_EQ(c.accel_thermal.order, 0);
}

// The error names the file, the line and the dotted key.
void expect_error(const std::string& text, int line, const std::string& key,
                  const std::string& why) {
  try {
    parse_calibration(text, "cal.toml");
    FAIL() << "accepted: " << key;
  } catch (const CalibrationFileError& e) {
    EXPECT_EQ(e.file(), "cal.toml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("cal.toml:" + std::to_string(line) + ":", 0), 0u)
        << e.what();
  }
}

TEST(CalibrationFile, UnknownKeyNamesLineAndKey) {
  expect_error(std::string(kMinimal) + "[thermal]\nreference_C = 20\naccel_coef_mps2 = 1\n", 23,
               "thermal.accel_coef_mps2", "unknown key");
  expect_error(std::string(kMinimal) + "[tempertaure]\n", 21, "tempertaure", "unknown section");
}

TEST(CalibrationFile, WrongLengthNamesLineAndKey) {
  std::string t = kMinimal;
  t.replace(t.find("coeff = [0, 1]"), 14, "coeff = [0, 1, 2]");
  expect_error(t, 13, "manufacturer.gyro.x.coeff", "expected 2 numbers, got 3");
  expect_error(std::string(kMinimal) + "[charge_injection]\nkappa = [0.0, 0.1]\n", 22,
               "charge_injection.kappa", "expected 16 numbers");
}

TEST(CalibrationFile, WrongTypeNamesLineAndKey) {
  std::string t = kMinimal;
  t.replace(t.find("serial = 7"), 10, "serial = \"7\"");
  expect_error(t, 2, "serial", "integer");
  t = kMinimal;
  t.replace(t.find("sigma = [0.01, 0.001]"), 21, "sigma = [0.01, \"x\"]");
  expect_error(t, 5, "manufacturer.accel.x.sigma", "expected a number, got string");
}

TEST(CalibrationFile, MissingCovarianceAndBadMatricesAreErrors) {
  std::string t = kMinimal;
  t.erase(t.find("sigma = [0.01, 0.001]\n"), 22);
  expect_error(t, 3, "manufacturer.accel.x.covariance", "covariance");
  t = kMinimal;
  t.replace(t.find("sigma = [0.01, 0.001]"), 21, "covariance = [[1, 2], [3, 1]]");
  expect_error(t, 5, "manufacturer.accel.x.covariance", "not symmetric");
  expect_error(std::string(kMinimal) + "[temperature]\naccel_offset_C = [1, 2, 3]\n", 22,
               "temperature.accel_scale_C_per_V", "give both");
}

TEST(CalibrationFile, MissingModelAndSyntaxErrors) {
  expect_error("format = 1\nserial = 3\n", 1, "paper", "[manufacturer]");
  expect_error("format = 1\nserial = 3\nx = [1,\n", 3, "", "end-of-file");
  expect_error("format = 2\nserial = 3\n", 1, "format", "expected the integer 1");
}

TEST(CalibrationFile, UnreadableFileNamesThePath) {
  try {
    read_calibration("/nonexistent/imu.toml");
    FAIL();
  } catch (const CalibrationFileError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/imu.toml");
  }
}

}  // namespace
}  // namespace navd::drv

// Encoders (the simulator's) decoded back: every field within the
// protocol's resolution (gps_encode.h, docs/gps.md), over many random epochs.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "drivers/gps/gps_encode.h"
#include "tests/gps/gps_test_util.h"

namespace navd::test {
namespace {

using namespace drv::gps;

constexpr double kR = 6378137.0;  // metres per radian of latitude, near enough for tolerances

struct Tol {
  double pos_m, h_m, vel_mps, sigma_m, sigma_v_mps;
};

// What a protocol carries beyond position and horizontal velocity.
struct Carries {
  bool vertical_velocity = true, alt_msl = true, anisotropic_sigma = true;
};

GpsEpoch random_epoch(std::mt19937& rng, const Carries& c) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  GpsEpoch e = reference_epoch();
  e.gps_ns += static_cast<std::int64_t>((u(rng) + 1.0) * 4e5) * 100000000LL;  // ~9 days, 10 Hz
  e.lat_rad = deg(80.0 * u(rng));
  e.lon_rad = deg(179.0 * u(rng));
  e.h_m = 500.0 + 1000.0 * u(rng);
  e.alt_msl_m = *e.h_m - 40.0 * u(rng);
  e.v_ne_mps = Eigen::Vector2d(30.0 * u(rng), 30.0 * u(rng));
  e.v_d_mps = 2.0 * u(rng);
  const double s = 0.5 + 0.4 * u(rng);
  e.sigma_r_n_m = Eigen::Vector3d(s, s, c.anisotropic_sigma ? 1.5 * s : s);
  e.sigma_v_mps = 0.05 + 0.04 * u(rng);
  e.fix = GpsFix::Differential;
  return e;
}

void expect_close(const GpsEpoch& in, const GpsEpoch& out, const Tol& t, const Carries& c) {
  EXPECT_EQ(out.gps_ns, in.gps_ns);
  EXPECT_EQ(out.fix, in.fix);
  EXPECT_EQ(out.num_sv, in.num_sv);
  EXPECT_NEAR(out.lat_rad, in.lat_rad, t.pos_m / kR);
  EXPECT_NEAR(out.lon_rad, in.lon_rad, t.pos_m / kR / std::cos(in.lat_rad));
  EXPECT_NEAR(*out.h_m, *in.h_m, t.h_m);
  if (c.alt_msl) {
    ASSERT_TRUE(out.alt_msl_m);
    EXPECT_NEAR(*out.alt_msl_m, *in.alt_msl_m, t.h_m);
  } else {
    EXPECT_FALSE(out.alt_msl_m);
  }
  EXPECT_NEAR((*out.v_ne_mps - *in.v_ne_mps).norm(), 0.0, t.vel_mps);
  if (c.vertical_velocity) {
    ASSERT_TRUE(out.v_d_mps);
    EXPECT_NEAR(*out.v_d_mps, *in.v_d_mps, t.vel_mps);
  } else {
    EXPECT_FALSE(out.v_d_mps);
  }
  EXPECT_NEAR((*out.sigma_r_n_m - *in.sigma_r_n_m).cwiseAbs().maxCoeff(), 0.0, t.sigma_m);
  if (t.sigma_v_mps > 0) {
    EXPECT_NEAR(*out.sigma_v_mps, *in.sigma_v_mps, t.sigma_v_mps);
  } else {
    EXPECT_FALSE(out.sigma_v_mps);  // NMEA has no velocity accuracy
  }
}

void round_trip(GpsProtocol p, const Tol& t, const Carries& c) {
  std::mt19937 rng(7);
  Bytes b;
  std::vector<GpsEpoch> in;
  for (int i = 0; i < 300; ++i) {
    in.push_back(random_epoch(rng, c));
    encode_epoch(p, in.back(), b);
  }
  const auto out = decode_all(b, p);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(out[i].protocol, p);
    expect_close(in[i], out[i], t, c);
  }
}

// 1e-7 arc-minute is 0.19 mm; heights 1 mm (each of altitude and
// separation rounds by 0.5 mm); 0.001 knot and 0.001 deg of course at 42 m/s.
TEST(RoundTrip, Nmea) {
  round_trip(GpsProtocol::Nmea, {1e-4, 1.0e-3, 1.3e-3, 0.5e-3, 0}, {false, true, true});
}
// 1e-7 deg is 11 mm (rounding: half); mm and mm/s; hAcc split over N and E.
TEST(RoundTrip, Ubx) {
  round_trip(GpsProtocol::Ubx, {5.6e-3, 0.5e-3, 0.9e-3, 0.5e-3, 0.5e-3}, {true, true, true});
}
// Doubles for position and velocity; floats for the (isotropic here) sigmas;
// BESTXYZ has no MSL altitude.
TEST(RoundTrip, Novatel) {
  round_trip(GpsProtocol::Novatel, {1e-6, 1e-6, 1e-9, 1e-6, 1e-6}, {true, false, false});
}

TEST(RoundTrip, NmeaSurveyFormatAndTalker) {
  Bytes b;
  NmeaSentences w;
  w.talker = "GN";
  encode_nmea(reference_epoch(), b, w);
  const std::string s(b.begin(), b.end());
  EXPECT_NE(s.find("$GNGGA,102030.40,4807.0387407,N,01130.9999259,W,4,14,0.80,"),
            std::string::npos)
      << s;
  EXPECT_NE(s.find(",545.432,M,46.91"), std::string::npos) << s;
  EXPECT_NE(s.find("$GNZDA,102030.40,13,12,2026,00,00*"), std::string::npos) << s;
}

// BESTXYZB carries ECEF sigmas only: NED sigmas that differ come back through
// the rotation's diagonal, bounded by the largest and smallest.
TEST(RoundTrip, NovatelAnisotropicSigmasStayWithinTheirRange) {
  GpsEpoch e = reference_epoch();
  e.sigma_r_n_m = Eigen::Vector3d(0.01, 0.02, 0.05);
  Bytes b;
  encode_bestxyzb(e, b);
  const auto out = decode_all(b);
  ASSERT_EQ(out.size(), 1u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE((*out[0].sigma_r_n_m)[i], 0.01 - 1e-6);
    EXPECT_LE((*out[0].sigma_r_n_m)[i], 0.05 + 1e-6);
  }
  EXPECT_NEAR(out[0].sigma_r_n_m->squaredNorm(), e.sigma_r_n_m->squaredNorm(), 1e-8);
}

TEST(RoundTrip, FixQualitiesSurviveEveryProtocol) {
  for (GpsProtocol p : {GpsProtocol::Nmea, GpsProtocol::Ubx, GpsProtocol::Novatel}) {
    for (GpsFix f : {GpsFix::Single, GpsFix::Differential, GpsFix::RtkFloat, GpsFix::RtkFixed}) {
      GpsEpoch e = reference_epoch();
      e.fix = f;
      Bytes b;
      encode_epoch(p, e, b);
      const auto out = decode_all(b, p);
      ASSERT_EQ(out.size(), 1u) << protocol_name(p);
      EXPECT_EQ(out[0].fix, f) << protocol_name(p) << " " << fix_name(f);
    }
  }
}

TEST(RoundTrip, EncodeRefusesAutoAndEpochsWithoutHeight) {
  Bytes b;
  EXPECT_THROW(encode_epoch(GpsProtocol::Auto, reference_epoch(), b), std::invalid_argument);
  GpsEpoch e = reference_epoch();
  e.h_m.reset();
  EXPECT_THROW(encode_epoch(GpsProtocol::Ubx, e, b), std::invalid_argument);
}

}  // namespace
}  // namespace navd::test

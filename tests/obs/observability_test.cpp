// Table 1 of the paper, the analytic cases: what the filter's own Gramian
// (info form, states scaled by their prior sigmas) says is observable at
// rest, driving straight and under manoeuvres. A state counts as observable
// when the noise-free posterior over prior variance falls below 0.5, and as
// unobservable when it stays above 0.9.
#include <gtest/gtest.h>

#include "tests/obs/obs_case.h"

namespace navd::test {
namespace {

double ratio(const obs::ObsResult& r, const std::string& name) {
  const int i = state_index(r, name);
  EXPECT_GE(i, 0) << name;
  return i < 0 ? 0.0 : r.windows.front().info.variance_ratio(i);
}

const char* const kMisalign[6] = {"misalign_g_xy", "misalign_g_xz", "misalign_g_yx",
                                  "misalign_g_yz", "misalign_g_zx", "misalign_g_zy"};

// At rest with GPS position, the heading and the vertical gyro bias (industrial
// gyros: the earth rate is below their bias) are not observable; the
// magnetometer makes them so.
TEST(Observability, StaticHeadingAndVerticalGyroBiasNeedTheMagnetometer) {
  const obs::ObsResult without = run_case({"obs-static", 90.0, false, false, 40.0});
  EXPECT_GT(ratio(without, "heading_rad"), 0.5);
  EXPECT_GT(ratio(without, "bias_gz_radps"), 0.9);
  // The vertical gyro bias lies (mostly) in the span of the three weakest
  // directions, all below the prior's information.
  const GramianAnalysis& a = without.windows.front().info;
  const int n = static_cast<int>(a.sv.size());
  EXPECT_LT(a.sv(n - 3), 1.0);
  EXPECT_GT(a.directions.row(state_index(without, "bias_gz_radps")).tail(3).squaredNorm(), 0.8)
      << obs::direction_text(a.directions.col(n - 1), without.names);

  const obs::ObsResult with = run_case({"obs-static", 90.0, true, false, 40.0});
  EXPECT_LT(ratio(with, "heading_rad"), 0.2);
  EXPECT_LT(ratio(with, "bias_gz_radps"), 0.5);
}

// A scale factor multiplies the specific force: at rest (0, 0, -g) the
// horizontal ones see nothing and the vertical one looks like the vertical
// bias; accelerations in the horizontal axes make those observable.
TEST(Observability, AccelScaleFactorsNeedSpecificForceChanges) {
  const obs::ObsResult rest = run_case({"obs-static", 90.0, true, true, 40.0});
  for (const char* s : {"scale_ax", "scale_ay", "scale_az"}) EXPECT_GT(ratio(rest, s), 0.9) << s;
  const obs::ObsResult moving = run_case({"obs-manoeuvre", 90.0, true, true, 40.0});
  for (const char* s : {"scale_ax", "scale_ay"}) EXPECT_LT(ratio(moving, s), 0.5) << s;
}

// The gyro misalignments multiply the angular rate: nothing at rest or
// straight ahead, observable (some of them) under manoeuvres.
TEST(Observability, GyroMisalignmentsOnlyUnderManoeuvres) {
  for (const char* sc : {"obs-static", "obs-straight"}) {
    const obs::ObsResult r = run_case({sc, 90.0, true, true, 40.0});
    for (const char* m : kMisalign) EXPECT_GT(ratio(r, m), 0.9) << sc << " " << m;
  }
  const obs::ObsResult r = run_case({"obs-manoeuvre", 90.0, true, true, 40.0});
  int observable = 0;
  for (const char* m : kMisalign) observable += ratio(r, m) < 0.5;
  EXPECT_GE(observable, 4);
}

}  // namespace
}  // namespace navd::test

// The paper's findings (sections 4.2, 4.3) on a shortened study: the static
// test's first two attitudes and the drive's first two minutes, from raw ADC
// records through the drivers, without the figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tests/support/temp_dir.h"
#include "tools/study/study.h"

namespace navd::test {
namespace {

template <class Row>
const Row& row(const std::vector<Row>& rows, const std::string& name) {
  for (const Row& r : rows)
    if (r.case_name == name) return r;
  throw std::runtime_error("no row of case " + name);
}

const study::AttitudeRow& row(const study::StudyResult& result, const std::string& window, const std::string& name) {
  for (const study::AttitudeRow& r : result.table.static_attitude)
    if (r.case_name == name && r.window == window) return r;
  throw std::runtime_error("no row " + window + " " + name);
}

void finds_the_static_attitudes(const study::StudyResult* result_) {
  EXPECT_EQ(result_->static_run.holds.size(), 2u);
  if (result_->static_run.holds.size() != 2u) return;
  EXPECT_EQ(result_->static_run.holds[0].label, "level");
  EXPECT_EQ(result_->static_run.holds[1].label, "roll -30");
}

// Fig. 6: with both calibrations roll, pitch and (the magnetometer's) heading
// are better than with none, in every attitude.
void both_beat_none_in_every_static_attitude(const study::StudyResult* result_) {
  for (const study::Window& w : result_->static_run.holds) {
    const auto& none = row(*result_, w.label, "none");
    const auto& both = row(*result_, w.label, "both");
    EXPECT_LT(both.max_err_deg, none.max_err_deg) << w.label;
    EXPECT_LT(std::abs(both.heading_err_deg), std::abs(none.heading_err_deg)) << w.label;
  }
}

// Fig. 7: after the off-line calibration the bias states are smaller, and
// not zero: they hold the sensor's own bias, no longer the decoder's model errors.
void biases_smaller_but_not_zero_after_offline(const study::StudyResult* result_) {
  for (const char* run : {"static", "van"}) {
    const study::BiasRow *online = nullptr, *both = nullptr;
    for (const study::BiasRow& b : result_->table.biases)
      if (b.scenario == run) (b.case_name == std::string("both") ? both : online) = &b;
    EXPECT_TRUE(online && both) << run;
    if (!online || !both) continue;
    EXPECT_LT(both->accel_mg.norm(), online->accel_mg.norm()) << run;
    EXPECT_LT(both->gyro_deg_per_h.norm(), online->gyro_deg_per_h.norm()) << run;
    EXPECT_GT(both->accel_mg.norm(), 0.5 * both->true_accel_mg.norm()) << run;
    EXPECT_LT((both->accel_mg - both->true_accel_mg).norm(), (online->accel_mg - online->true_accel_mg).norm())
        << run;
  }
}

// Figs. 8 and 9 on the drive: roll, pitch and heading better with both; the
// GPS track is used only while moving.
void both_beat_none_on_the_drive(const study::StudyResult* result_) {
  const auto& none = row(result_->table.drive, "none");
  const auto& both = row(result_->table.drive, "both");
  EXPECT_LT(both.roll_rms_deg, none.roll_rms_deg);
  EXPECT_LT(both.pitch_rms_deg, none.pitch_rms_deg);
  const auto& hn = row(result_->table.heading, "none");
  const auto& hb = row(result_->table.heading, "both");
  EXPECT_LT(hb.truth_rms_deg, hn.truth_rms_deg);
  EXPECT_GT(hb.moving, 0);
  EXPECT_GT(hb.stopped, 0);
  const study::HeadingResidual r = study::heading_residual(result_->drive, result_->drive.cases.back());
  EXPECT_FALSE(r.t_s.empty());
  EXPECT_EQ(std::count_if(r.t_s.begin(), r.t_s.end(), [](double t) { return t < 60.0; }), 0)
      << "the van is at rest for its first minute: no track angle then";
}

// One shortened study (about 4 s) for all the checks, with the default
// off-line IMU calibration: navtool cal's fit of the recorded card's tilt and
// turn tables (its weak direction held, so that it holds off 1 g on the drive).
TEST(Study, ReproducesThePapersOrdering) {
  const TempDir dir;
  study::StudyOptions o;
  o.out_dir = dir.path();
  o.static_s = 390.0;  // level, then roll -30 deg
  o.drive_s = 150.0;   // the rest, moving off, the first left circle
  o.output_rate_hz = 5.0;
  o.plots = false;
  const study::StudyResult r = study::run_study(o);
  finds_the_static_attitudes(&r);
  both_beat_none_in_every_static_attitude(&r);
  biases_smaller_but_not_zero_after_offline(&r);
  both_beat_none_on_the_drive(&r);
}

// With navtool cal's own fit (tilt and turn tables of the recorded card), at
// rest: the off-line cases decode with cal-imu/calibration.toml, not the
// recording's own file, and must still beat no calibration, with the bias
// states holding less.
TEST(Study, NavtoolCalFitBeatsNoCalibrationAtRest) {
  const TempDir dir;
  study::StudyOptions o;
  o.out_dir = dir.path();
  o.static_s = 200.0;  // the level attitude
  o.drive_s = 30.0;    // at rest
  o.output_rate_hz = 5.0;
  o.plots = false;
  const study::StudyResult r = study::run_study(o);
  EXPECT_NE(r.imu_summary.find("navtool cal accel"), std::string::npos) << r.imu_summary;
  for (const study::CaseRun& c : r.static_run.cases)  // decoded with the fit, or the recording's own file
    EXPECT_EQ(c.calibration_source.find("cal-imu/calibration.toml") != std::string::npos, c.c.offline)
        << c.c.name << ": " << c.calibration_source;
  EXPECT_LT(row(r, "level", "both").max_err_deg, row(r, "level", "none").max_err_deg);
  const study::BiasRow& online = r.table.biases.at(0);
  const study::BiasRow& both = r.table.biases.at(1);
  ASSERT_EQ(online.case_name, "online");
  ASSERT_EQ(both.case_name, "both");
  EXPECT_LT(both.accel_mg.norm(), online.accel_mg.norm());
}

}  // namespace
}  // namespace navd::test

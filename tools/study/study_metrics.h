// The study's table of errors (docs/study.md), one part per figure of the
// paper: roll and pitch in the static attitudes (Fig. 6), the estimated
// biases (Fig. 7), heading against the GPS track angle while moving (Fig. 8)
// and roll and pitch on the drive with its hard brake and ramp (Fig. 9).
// Errors are the solution minus the simulation's truth; the heading
// residual is the solution's heading minus the receiver's track angle, as
// the paper had it (no truth there).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "tools/study/study_run.h"

namespace navd::study {

/// Track angle is taken only above this GPS ground speed: stopped, the
/// receiver's course is the direction of its velocity noise (Fig. 8, top).
constexpr double kTrackMinSpeed_mps = 2.0;
/// The drive's roll and pitch errors are taken after the initial rest.
constexpr double kDriveFrom_s = 60.0;

struct AttitudeRow {  // Fig. 6, and Fig. 9's events
  std::string window, case_name;
  double roll_deg = 0, pitch_deg = 0;        // mean estimate
  double roll_err_deg = 0, pitch_err_deg = 0;  // mean error
  double max_err_deg = 0;                      // largest roll or pitch error
  double heading_err_deg = 0;                  // mean heading error (the magnetometer's, at rest)
};

struct BiasRow {  // Fig. 7: over the run's last window (static: the last attitude; drive: the parked end)
  std::string scenario, case_name, window;
  Eigen::Vector3d accel_mg = Eigen::Vector3d::Zero(), gyro_deg_per_h = Eigen::Vector3d::Zero();
  // The sensor's own bias there (the simulation's; the decoder's model errors come on top)
  Eigen::Vector3d true_accel_mg = Eigen::Vector3d::Zero(), true_gyro_deg_per_h = Eigen::Vector3d::Zero();
};

struct HeadingRow {  // Fig. 8
  std::string case_name;
  double mean_deg = 0, rms_deg = 0, max_deg = 0;  // heading - GPS track, moving
  double truth_rms_deg = 0;                       // heading - true heading at the same epochs
  int moving = 0, stopped = 0;                    // GPS epochs used and left out
};

struct DriveRow {  // Fig. 9: the whole drive from kDriveFrom_s
  std::string case_name;
  double roll_rms_deg = 0, pitch_rms_deg = 0, roll_max_deg = 0, pitch_max_deg = 0;
};

struct StudyTable {
  std::vector<AttitudeRow> static_attitude, drive_events;
  std::vector<BiasRow> biases;
  std::vector<HeadingRow> heading;
  std::vector<DriveRow> drive;
};

/// The table from the static run (its holds) and the drive (its GPS, events).
StudyTable measure(const ScenarioRun& static_run, const ScenarioRun& drive);

/// Markdown tables, units in the headers.
std::string table_markdown(const StudyTable& t);

/// The heading residual (deg, solution - GPS track) at each moving GPS epoch
/// of the drive for one case, with its time (s): Fig. 8's bottom.
struct HeadingResidual {
  std::vector<double> t_s, track_deg, residual_deg;
};
HeadingResidual heading_residual(const ScenarioRun& drive, const CaseRun& c);

}  // namespace navd::study

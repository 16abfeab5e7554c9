#include "tools/study/study_metrics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/units.h"

namespace navd::study {
namespace {

constexpr int kRoll = 6, kPitch = 7, kHeading = 8;  // post::error_component_names()
constexpr double kMps2ToMg = 1e3 / kG0_mps2;
constexpr double kRadpsToDegph = kRadToDeg * 3600.0;

double wrap_deg(double a) { return std::remainder(a, 360.0); }

// Index of the row of sorted times t nearest to x.
std::size_t nearest(const std::vector<double>& t, double x) {
  const auto it = std::lower_bound(t.begin(), t.end(), x);
  if (it == t.begin()) return 0;
  if (it == t.end()) return t.size() - 1;
  return (x - *(it - 1) <= *it - x) ? static_cast<std::size_t>(it - t.begin() - 1)
                                    : static_cast<std::size_t>(it - t.begin());
}

std::vector<double> eval_times(const post::EvalResult& e) {
  std::vector<double> t(e.epochs.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = e.epochs[k].t_s;
  return t;
}

AttitudeRow attitude_in(const Window& w, const CaseRun& c) {
  AttitudeRow r;
  r.window = w.label, r.case_name = c.c.name;
  int n = 0;
  for (std::size_t k = 0; k < c.solution.rows(); ++k) {
    const double t = c.solution.t_s(k);
    if (t < w.t0_s || t > w.t1_s) continue;
    const Eigen::Vector3d rpy = c.solution.rpy_rad(k) * kRadToDeg;
    r.roll_deg += rpy.x(), r.pitch_deg += rpy.y(), ++n;
  }
  int m = 0;
  for (const post::EvalEpoch& e : c.eval.epochs) {
    if (e.t_s < w.t0_s || e.t_s > w.t1_s) continue;
    r.roll_err_deg += e.error(kRoll), r.pitch_err_deg += e.error(kPitch), ++m;
    r.heading_err_deg += e.error(kHeading);
    r.max_err_deg = std::max({r.max_err_deg, std::abs(e.error(kRoll)), std::abs(e.error(kPitch))});
  }
  if (n) r.roll_deg /= n, r.pitch_deg /= n;
  if (m) r.roll_err_deg /= m, r.pitch_err_deg /= m, r.heading_err_deg /= m;
  return r;
}

// The estimated biases' mean over the window, and the simulated sensor's.
BiasRow biases_in(const ScenarioRun& run, const Window& w, const CaseRun& c) {
  BiasRow r;
  r.scenario = run.scenario, r.case_name = c.c.name, r.window = w.label;
  const char* a[3] = {"bias_ax_mps2", "bias_ay_mps2", "bias_az_mps2"};
  const char* g[3] = {"bias_gx_radps", "bias_gy_radps", "bias_gz_radps"};
  int n = 0;
  for (std::size_t k = 0; k < c.solution.rows(); ++k) {
    const double t = c.solution.t_s(k);
    if (t < w.t0_s || t > w.t1_s) continue;
    for (int i = 0; i < 3; ++i) {
      r.accel_mg(i) += c.solution.value(k, a[i]) * kMps2ToMg;
      r.gyro_deg_per_h(i) += c.solution.value(k, g[i]) * kRadpsToDegph;
    }
    ++n;
  }
  if (n) r.accel_mg /= n, r.gyro_deg_per_h /= n;
  int m = 0;
  for (const sim::SensorTruth& s : run.truth_errors) {
    const double t = ns_to_s(s.t_ns);
    if (t < w.t0_s || t > w.t1_s) continue;
    r.true_accel_mg += s.errors.b_a_mps2 * kMps2ToMg;
    r.true_gyro_deg_per_h += s.errors.b_g_radps * kRadpsToDegph;
    ++m;
  }
  if (m) r.true_accel_mg /= m, r.true_gyro_deg_per_h /= m;
  return r;
}

HeadingRow heading_stats(const ScenarioRun& drive, const CaseRun& c) {
  HeadingRow r;
  r.case_name = c.c.name;
  const HeadingResidual h = heading_residual(drive, c);
  const std::vector<double> te = eval_times(c.eval);
  double sum = 0, sum2 = 0, truth2 = 0;
  for (std::size_t k = 0; k < h.t_s.size(); ++k) {
    const double e = h.residual_deg[k];
    sum += e, sum2 += e * e, r.max_deg = std::max(r.max_deg, std::abs(e));
    if (!te.empty()) truth2 += std::pow(c.eval.epochs[nearest(te, h.t_s[k])].error(kHeading), 2);
  }
  r.moving = static_cast<int>(h.t_s.size());
  r.stopped = static_cast<int>(drive.gps.size()) - r.moving;
  if (r.moving) {
    r.mean_deg = sum / r.moving;
    r.rms_deg = std::sqrt(sum2 / r.moving);
    r.truth_rms_deg = std::sqrt(truth2 / r.moving);
  }
  return r;
}

DriveRow drive_stats(const CaseRun& c) {
  DriveRow r;
  r.case_name = c.c.name;
  double s_roll = 0, s_pitch = 0;
  int n = 0;
  for (const post::EvalEpoch& e : c.eval.epochs) {
    if (e.t_s < kDriveFrom_s) continue;
    s_roll += e.error(kRoll) * e.error(kRoll), s_pitch += e.error(kPitch) * e.error(kPitch), ++n;
    r.roll_max_deg = std::max(r.roll_max_deg, std::abs(e.error(kRoll)));
    r.pitch_max_deg = std::max(r.pitch_max_deg, std::abs(e.error(kPitch)));
  }
  if (n) r.roll_rms_deg = std::sqrt(s_roll / n), r.pitch_rms_deg = std::sqrt(s_pitch / n);
  return r;
}

// The run's last stretch: the last static attitude, or the drive's end.
Window last_window(const ScenarioRun& run) {
  if (!run.holds.empty()) return run.holds.back();
  return {"last 60 s", std::max(0.0, run.duration_s - 60.0), run.duration_s};
}

}  // namespace

HeadingResidual heading_residual(const ScenarioRun& drive, const CaseRun& c) {
  HeadingResidual h;
  if (c.solution.rows() == 0) return h;
  const std::vector<double> ts = c.solution.column("t_s");
  for (const GpsSample& g : drive.gps) {
    if (!g.has_velocity || g.v_n_mps.head<2>().norm() < kTrackMinSpeed_mps) continue;
    const double t = ns_to_s(g.t_ns);
    if (t < ts.front() || t > ts.back()) continue;
    const double track = std::atan2(g.v_n_mps.y(), g.v_n_mps.x()) * kRadToDeg;
    const double yaw = c.solution.rpy_rad(nearest(ts, t)).z() * kRadToDeg;
    h.t_s.push_back(t);
    h.track_deg.push_back(track);
    h.residual_deg.push_back(wrap_deg(yaw - track));
  }
  return h;
}

StudyTable measure(const ScenarioRun& static_run, const ScenarioRun& drive) {
  StudyTable t;
  for (const Window& w : static_run.holds)
    for (const CaseRun& c : static_run.cases) t.static_attitude.push_back(attitude_in(w, c));
  for (const Window& w : drive.events)
    for (const CaseRun& c : drive.cases) t.drive_events.push_back(attitude_in(w, c));
  for (const ScenarioRun* run : {&static_run, &drive})
    for (const CaseRun& c : run->cases)
      if (c.c.online) t.biases.push_back(biases_in(*run, last_window(*run), c));
  for (const CaseRun& c : drive.cases) {
    t.heading.push_back(heading_stats(drive, c));
    t.drive.push_back(drive_stats(c));
  }
  return t;
}

std::string table_markdown(const StudyTable& t) {
  std::ostringstream s;
  s << std::fixed;
  const auto vec = [&s](const Eigen::Vector3d& v, int p) {
    s << std::setprecision(p) << v.x() << " " << v.y() << " " << v.z();
  };
  const auto attitudes = [&s](const char* first, const std::vector<AttitudeRow>& rows) {
    if (rows.empty()) {
      s << "(no " << first << " in the simulated time)\n";
      return;
    }
    s << "| " << first << " | case | roll deg | pitch deg | roll error deg | pitch error deg | max error deg | heading error deg |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const AttitudeRow& r : rows)
      s << "| " << r.window << " | " << r.case_name << std::setprecision(3) << " | " << r.roll_deg << " | "
        << r.pitch_deg << " | " << std::setprecision(4) << r.roll_err_deg << " | " << r.pitch_err_deg << " | "
        << r.max_err_deg << " | " << r.heading_err_deg << " |\n";
  };
  s << "Static attitudes (Fig. 6; the last two thirds of each hold):\n\n";
  attitudes("attitude", t.static_attitude);
  s << "\nEstimated biases (Fig. 7; mean over the window), x y z, beside the simulated sensor's own:\n\n"
    << "| run | window | case | accel mg | gyro deg/h | sensor accel mg | sensor gyro deg/h |\n"
    << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const BiasRow& r : t.biases) {
    s << "| " << r.scenario << " | " << r.window << " | " << r.case_name << " | ";
    vec(r.accel_mg, 3), s << " | ", vec(r.gyro_deg_per_h, 2), s << " | ", vec(r.true_accel_mg, 3);
    s << " | ", vec(r.true_gyro_deg_per_h, 2), s << " |\n";
  }
  s << "\nHeading against the GPS track angle while moving (Fig. 8; ground speed above " << std::setprecision(1)
    << kTrackMinSpeed_mps << " m/s):\n\n"
    << "| case | mean deg | RMS deg | max deg | RMS against truth deg | epochs moving | left out (stopped) |\n"
    << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const HeadingRow& r : t.heading)
    s << "| " << r.case_name << std::setprecision(3) << " | " << r.mean_deg << " | " << r.rms_deg << " | "
      << r.max_deg << " | " << r.truth_rms_deg << " | " << r.moving << " | " << r.stopped << " |\n";
  s << "\nRoll and pitch on the drive (Fig. 9; errors from " << std::setprecision(0) << kDriveFrom_s
    << " s):\n\n| case | roll RMS deg | pitch RMS deg | roll max deg | pitch max deg |\n"
    << "| --- | --- | --- | --- | --- |\n";
  for (const DriveRow& r : t.drive)
    s << "| " << r.case_name << std::setprecision(4) << " | " << r.roll_rms_deg << " | " << r.pitch_rms_deg
      << " | " << r.roll_max_deg << " | " << r.pitch_max_deg << " |\n";
  s << "\n";
  attitudes("event", t.drive_events);
  return s.str();
}

}  // namespace navd::study

#include "tools/study/study_cases.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <sstream>

#include "runtime/magnetic_setup.h"
#include "drivers/imu/calibration_file.h"
#include "tools/cal/cal_csv.h"
#include "tools/cal/mag_cal_file.h"
#include "tools/cal/mag_fit.h"
#include "tools/cal/tables.h"
#include "tools/sim/cal_sim.h"

namespace navd::study {
namespace {

// Wide enough for the uncalibrated fluxgate (hard iron ~3.6 uT, soft iron a few %).
constexpr double kOpenMagnitudeGate_nT = 20000.0;
constexpr double kOpenDipGate_rad = M_PI / 2.0;

}  // namespace

const std::array<StudyCase, 4>& study_cases() {
  static const std::array<StudyCase, 4> c{{
      {"none", "no off-line calibration", false, false},
      {"offline", "off-line only", true, false},
      {"online", "on-line bias states only", false, true},
      {"both", "off-line and on-line", true, true},
  }};
  return c;
}

MagCorrection offline_mag_calibration(const NavdConfig& cfg, std::uint64_t seed, const std::string& dir,
                                      std::string& summary) {
  sim::simulate_calibration("cal-mag", seed, dir);
  const MagneticReference ref = runtime::magnetic_reference(cfg.filter);
  const double F = ref.field_n_nT(sim::calibration_site(), sim::calibration_decimal_year()).norm();
  const cal::CalCsv in(dir + "/mag.csv", {"mag_x_nT", "mag_y_nT", "mag_z_nT"});
  const std::vector<double> x = in.numbers("mag_x_nT"), y = in.numbers("mag_y_nT"), z = in.numbers("mag_z_nT");
  std::vector<Eigen::Vector3d> m(x.size());
  for (std::size_t k = 0; k < m.size(); ++k) m[k] = {x[k], y[k], z[k]};
  const cal::MagFit f = cal::fit_magnetometer(m, F);
  cal::write_mag_calibration(f, dir + "/mag_cal.toml");
  std::ostringstream s;
  s.precision(4);
  s << "magnetometer: navtool cal mag on " << m.size() << " cal-mag samples (" << dir
    << "/mag.csv), field norm residual " << f.norm_rms_before_nT << " nT RMS before, " << f.norm_rms_after_nT
    << " nT after; hard iron [" << f.b_nT.transpose() << "] nT";
  summary = s.str();
  return {f.b_nT, f.soft_iron()};
}

std::string offline_imu_calibration(const drv::ImuCalibration& card, std::uint64_t seed, const std::string& dir,
                                    std::string& summary) {
  sim::simulate_calibration("cal-tilt", seed, dir, &card);
  sim::simulate_calibration("cal-turn", seed, dir, &card);
  const cal::InertialResult accel = cal::calibrate_tilt_table(dir + "/tilt.csv", sim::calibration_site());
  const cal::InertialResult gyro = cal::calibrate_turn_table(dir + "/turn.csv", sim::calibration_site().lat_rad);
  drv::ImuCalibration c = card;
  std::ostringstream s;
  s.precision(3);
  s << "IMU: navtool cal accel on " << accel.positions.size() << " tilt-table positions and gyro on "
    << gyro.positions.size() << " turn-table positions of the recorded card (" << dir
    << "), residual RMS per axis, equations 2 / 3 against the manufacturer's scale and bias:";
  for (const cal::InertialResult* r : {&accel, &gyro}) {
    cal::store(*r, c);
    const bool is_accel = r->sensor == cal::Sensor::Accel;
    const std::string report = dir + (is_accel ? "/accel_fit.txt" : "/gyro_fit.txt");
    std::ofstream out(report);
    out << cal::describe(*r);
    if (!out) throw std::runtime_error(report + ": cannot write the file");
    s << (is_accel ? " accel" : "; gyro");
    for (const cal::AxisResult& a : r->axes) s << " " << a.paper.rms() << " / " << a.mfr.rms();
    s << (is_accel ? " m/s^2" : " rad/s");
  }
  const std::string file = std::filesystem::absolute(dir + "/calibration.toml").string();
  drv::write_calibration_file(c, file);
  summary = s.str() + "; " + file;
  return file;
}

NavdConfig case_config(const NavdConfig& recorded, const StudyCase& c, const std::string& imu_file,
                       const MagCorrection& mag, double output_rate_hz) {
  NavdConfig cfg = recorded;
  cfg.devices.imu.model = c.offline ? drv::CalibrationModel::Paper : drv::CalibrationModel::Manufacturer;
  if (c.offline) cfg.devices.imu_calibration_file = imu_file;
  MagConfig& m = cfg.filter.mag;
  if (c.offline) {
    m.hard_iron_nT = mag.hard_iron_nT;
    m.soft_iron = mag.soft_iron;
  } else {
    m.hard_iron_nT.setZero();
    m.soft_iron.setIdentity();
    m.magnitude_gate_nT = std::max(m.magnitude_gate_nT, kOpenMagnitudeGate_nT);
    m.dip_gate_rad = std::max(m.dip_gate_rad, kOpenDipGate_rad);
  }
  cfg.filter.states.accel_bias = cfg.filter.states.gyro_bias = c.online;
  cfg.filter.filter.output_rate_hz = output_rate_hz;
  return cfg;
}

}  // namespace navd::study

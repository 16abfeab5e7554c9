#include "tools/study/study_cases.h"

#include <algorithm>
#include <sstream>

#include "runtime/magnetic_setup.h"
#include "tools/cal/cal_csv.h"
#include "tools/cal/mag_cal_file.h"
#include "tools/cal/mag_fit.h"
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

NavdConfig case_config(const NavdConfig& recorded, const StudyCase& c, const MagCorrection& mag,
                       double output_rate_hz) {
  NavdConfig cfg = recorded;
  cfg.devices.imu.model = c.offline ? drv::CalibrationModel::Paper : drv::CalibrationModel::Manufacturer;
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

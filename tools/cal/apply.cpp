#include "tools/cal/apply.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "drivers/imu/calibration_file.h"
#include "tools/cal/cal_csv.h"

namespace navd::cal {
namespace {

struct Triad {
  std::array<std::string, 3> in, out;
};
const Triad kAccel{{"v_ax_V", "v_ay_V", "v_az_V"}, {"accel_x_mps2", "accel_y_mps2", "accel_z_mps2"}};
const Triad kGyro{{"v_gx_V", "v_gy_V", "v_gz_V"}, {"gyro_x_radps", "gyro_y_radps", "gyro_z_radps"}};
const Triad kMag{{"mag_x_nT", "mag_y_nT", "mag_z_nT"}, {"mag_x_nT", "mag_y_nT", "mag_z_nT"}};

bool has_all(const CalCsv& in, const Triad& t) {
  return in.has(t.in[0]) && in.has(t.in[1]) && in.has(t.in[2]);
}

bool polynomial(const std::array<drv::AxisFit, 3>& paper, const std::array<drv::AxisFit, 3>& mfr,
                bool manufacturer, const std::array<int, 9>* gyro_terms, drv::TriadPolynomial& p) {
  const auto& fits = manufacturer ? mfr : paper;
  if (fits[0].c.empty()) return false;
  if (manufacturer)
    p = drv::TriadPolynomial(fits, drv::kManufacturerTerms);
  else if (gyro_terms)
    p = drv::TriadPolynomial(fits, *gyro_terms);
  else
    p = drv::TriadPolynomial(fits, drv::kAccelTerms);
  return true;
}

}  // namespace

Calibrations load_calibrations(const std::vector<std::string>& paths) {
  Calibrations c;
  for (const std::string& p : paths) {
    if (is_mag_calibration(p)) {
      c.mag = read_mag_calibration(p);
      c.has_mag = true;
    } else {
      c.imu = drv::read_calibration(p);
      c.has_imu = true;
    }
  }
  return c;
}

bool accel_polynomial(const Calibrations& c, drv::TriadPolynomial& p) {
  return c.has_imu && polynomial(c.imu.accel, c.imu.accel_mfr, c.manufacturer, nullptr, p);
}

bool gyro_polynomial(const Calibrations& c, drv::TriadPolynomial& p) {
  return c.has_imu && polynomial(c.imu.gyro, c.imu.gyro_mfr, c.manufacturer, &drv::kGyroTerms, p);
}

std::string apply_calibrations(const Calibrations& c, const std::string& in_csv, const std::string& out_csv) {
  const CalCsv in(in_csv, {});
  drv::TriadPolynomial pa, pg;
  const bool accel = has_all(in, kAccel) && accel_polynomial(c, pa);
  const bool gyro = has_all(in, kGyro) && gyro_polynomial(c, pg);
  const bool mag = has_all(in, kMag) && c.has_mag;
  if (!accel && !gyro && !mag)
    throw std::invalid_argument(in_csv +
                                ": none of its raw columns (v_ax_V.., v_gx_V.., mag_x_nT..) "
                                "is covered by the calibration given");
  const bool thermal = in.has("temp_C");
  std::vector<std::string> names = in.names();
  struct Job {
    const Triad* t;
    std::array<std::size_t, 3> col;
  };
  std::vector<Job> jobs;
  for (const auto& [on, t] : {std::pair{accel, &kAccel}, std::pair{gyro, &kGyro}, std::pair{mag, &kMag}}) {
    if (!on) continue;
    Job j{t, {}};
    for (int i = 0; i < 3; ++i) {
      j.col[i] = in.column(t->in[i]);
      names[j.col[i]] = t->out[i];
    }
    jobs.push_back(j);
  }
  std::ofstream out(out_csv, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(out_csv + ": cannot write");
  for (std::size_t k = 0; k < names.size(); ++k) out << (k ? "," : "") << names[k];
  out << '\n';
  const std::size_t tcol = thermal ? in.column("temp_C") : 0;
  std::vector<std::string> row(names.size());
  char buf[40];
  for (std::size_t r = 0; r < in.rows(); ++r) {
    for (std::size_t k = 0; k < names.size(); ++k) row[k] = in.text(r, k);
    const Eigen::Vector3d T = Eigen::Vector3d::Constant(thermal ? in.number(r, tcol) : 0.0);
    for (const Job& j : jobs) {
      const Eigen::Vector3d x(in.number(r, j.col[0]), in.number(r, j.col[1]), in.number(r, j.col[2]));
      Eigen::Vector3d y;
      if (j.t == &kMag)
        y = c.mag.apply(x);
      else if (j.t == &kAccel)
        y = pa(x) - (thermal ? c.imu.accel_thermal.bias(T) : Eigen::Vector3d::Zero());
      else
        y = pg(x) - (thermal ? c.imu.gyro_thermal.bias(T) : Eigen::Vector3d::Zero());
      for (int i = 0; i < 3; ++i) {
        std::snprintf(buf, sizeof buf, "%.12g", y(i));
        row[j.col[i]] = buf;
      }
    }
    for (std::size_t k = 0; k < row.size(); ++k) out << (k ? "," : "") << row[k];
    out << '\n';
  }
  if (!out.flush()) throw std::runtime_error(out_csv + ": write failed");
  std::string what;
  for (const auto& [on, name] :
       {std::pair{accel, "accelerometers"}, std::pair{gyro, "gyros"}, std::pair{mag, "magnetometer"}})
    if (on) what += (what.empty() ? "" : ", ") + std::string(name);
  return what + (thermal && (accel || gyro) ? " (thermal bias at temp_C removed)" : "") + ": " +
         std::to_string(in.rows()) + " rows";
}

}  // namespace navd::cal

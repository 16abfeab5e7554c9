#include "tools/sim/sim_writer.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/units.h"
#include "drivers/imu/calibration_file.h"
#include "filter/earth.h"
#include "filter/rotation.h"
#include "io/csv_writer.h"
#include "io/gps_csv.h"
#include "io/imu_csv.h"
#include "io/mag_csv.h"
#include "io/nav_csv.h"
#include "io/nav_table.h"
#include "tools/sim/raw_writer.h"
#include "tools/sim/sim_metadata.h"
#include "tools/sim/sim_devices.h"

namespace navd::sim {
namespace {

void write_sensor_truth(const std::string& path, const std::vector<SensorTruth>& truth,
                        const std::string& comment) {
  io::CsvWriter out(path, io::column_specs(truth_sensor_columns()), comment);
  std::vector<double> row;
  for (const SensorTruth& s : truth) {
    const ImuErrors& e = s.errors;
    row.assign({ns_to_s(s.t_ns)});
    for (const auto* v : {&e.b_a_mps2, &e.b_g_radps, &e.s_a, &e.n_a, &e.s_g}) {
      row.insert(row.end(), v->data(), v->data() + 3);
    }
    row.insert(row.end(), e.a_g.data(), e.a_g.data() + 6);
    row.insert(row.end(), s.temp_a_C.data(), s.temp_a_C.data() + 3);
    out.write_row(row);
  }
  out.close();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write the file");
}

}  // namespace

io::NavTable truth_table(const std::vector<NavState>& truth) {
  io::NavTable t(io::nav_columns());
  t.reserve(truth.size());
  for (const NavState& s : truth) {
    const Geodetic g = earth::ecef_to_geodetic(s.r_e_m);
    const Eigen::Matrix3d C_e_n = earth::C_n_e(g.lat_rad, g.lon_rad).transpose();
    const Eigen::Vector3d v_n = C_e_n * s.v_e_mps;
    const Eigen::Vector3d rpy = C_b_n_to_euler(C_e_n * s.q_b_e.toRotationMatrix()) * kRadToDeg;
    const double row[] = {ns_to_s(s.t_ns), g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg, g.h_m, v_n.x(),
                          v_n.y(), v_n.z(), rpy.x(), rpy.y(), rpy.z()};
    t.add_row(row);
  }
  return t;
}

const std::vector<std::string>& truth_sensor_columns() {
  // clang-format off
  static const std::vector<std::string> c = {
      "t_s",
      "bias_ax_mps2", "bias_ay_mps2", "bias_az_mps2",
      "bias_gx_radps", "bias_gy_radps", "bias_gz_radps",
      "scale_ax", "scale_ay", "scale_az",
      "nonorth_a_yx", "nonorth_a_zx", "nonorth_a_zy",
      "scale_gx", "scale_gy", "scale_gz",
      "misalign_g_xy", "misalign_g_xz", "misalign_g_yx",
      "misalign_g_yz", "misalign_g_zx", "misalign_g_zy",
      "temp_ax_C", "temp_ay_C", "temp_az_C"};
  // clang-format on
  return c;
}

void write_simulation(const Simulation& sim, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the directory: " + ec.message());
  const std::string comment = "navtool sim --scenario " + sim.scenario.name + " --seed " +
                              std::to_string(sim.seed) +
                              (sim.scenario.perfect ? " (error-free)" : "");
  const auto path = [&dir](const char* name) {
    return (std::filesystem::path(dir) / name).string();
  };
  io::write_imu_csv(path("imu.csv"), sim.imu, comment);
  io::write_gps_csv(path("gps.csv"), sim.gps, comment);
  if (!sim.mag.empty()) io::write_mag_csv(path("mag.csv"), sim.mag, comment);
  io::write_table_csv(path("truth.csv"), truth_table(sim.truth), comment + ": true IMU-centre trajectory");
  write_sensor_truth(path("truth_sensors.csv"), sim.sensor_truth, comment + ": true sensor errors");

  drv::write_calibration_file(sim.imu_calibration, path(kCalibrationFile));
  if (sim.scenario.raw.enabled) write_raw_navlog(sim, path("raw.navlog"));
  write_text(path("truth_params.json"), truth_params_json(sim));

  const char* what = sim.scenario.user_config.present
                         ? ": the configuration a user writes from the datasheet and an Allan plot "
                           "(the truth: truth_params.json)\n"
                         : ": the filter configuration matching the simulated sensors\n";
  write_text(path("navd.toml"), "# " + comment + what + to_toml(sim.config));
}

}  // namespace navd::sim

#include "tools/sim/sim_metadata.h"

#include <nlohmann/json.hpp>

#include "core/units.h"
#include "filter/rotation.h"

namespace navd::sim {
namespace {

using nlohmann::json;

json vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

json mat3(const Eigen::Matrix3d& M) {
  json rows = json::array();
  for (int i = 0; i < 3; ++i) rows.push_back(vec(M.row(i).transpose()));
  return rows;
}

}  // namespace

std::string truth_params_json(const Simulation& sim) {
  const Scenario& sc = sim.scenario;
  const DrawnParameters& d = sim.drawn;
  const ImuErrors& e = d.turn_on;
  json imu = {
      {"rate_hz", sc.imu.rate_hz},
      {"data", sc.mems.increments ? "increment" : "rate"},
      {"sample_timing", to_string(sc.mems.timing)},
      {"time_offset_s", d.imu_time_offset_s},
      {"jitter_sigma_s", sc.mems.jitter_s},
      {"dropped_samples", d.imu_dropped},
      {"imu_to_vehicle_rpy_deg", vec(C_b_n_to_euler(d.C_imu_vehicle) * kRadToDeg)},
      {"turn_on_bias_gyro_radps", vec(e.b_g_radps)},
      {"turn_on_bias_accel_mps2", vec(e.b_a_mps2)},
      {"scale_accel", vec(e.s_a)},
      {"nonorth_accel", vec(e.n_a)},
      {"scale_gyro", vec(e.s_g)},
      {"misalign_gyro", vec(e.a_g)},
      {"gyro_g_sensitivity_radps_per_mps2", mat3(d.gyro_g_sensitivity)},
      {"gyro_arw_rad_per_sqrts", sc.imu.gyro_arw_rad_per_sqrts},
      {"accel_vrw_mps_per_sqrts", sc.imu.accel_vrw_mps_per_sqrts},
      {"bias_instability_model", sc.mems.flicker_bias ? "flicker" : "gauss_markov"},
      {"gyro_bias_instability_radps", sc.imu.gyro_bias_instability_radps},
      {"accel_bias_instability_mps2", sc.imu.accel_bias_instability_mps2},
      {"engine_hz", d.engine_hz},
      {"engine_amplitude_gyro_radps", {vec(d.engine_amplitude.block<3, 1>(0, 0)), vec(d.engine_amplitude.block<3, 1>(0, 1))}},
      {"engine_amplitude_accel_mps2", {vec(d.engine_amplitude.block<3, 1>(3, 0)), vec(d.engine_amplitude.block<3, 1>(3, 1))}},
  };
  json fixes = json::array(), multipath = json::array(), outages = json::array();
  for (const FixSpan& f : d.receiver.fixes) fixes.push_back({f.t0_s, f.t1_s, fix_code(f.state)});
  for (const MultipathJump& j : d.receiver.multipath)
    multipath.push_back({j.t0_s, j.t1_s, j.dr_n_m.x(), j.dr_n_m.y(), j.dr_n_m.z()});
  for (const auto& o : sc.gps.outages_s) outages.push_back({o[0], o[1]});
  for (const auto& o : d.receiver.outages_s) outages.push_back({o[0], o[1]});
  json gps = {
      {"rate_hz", d.receiver.rate_hz},
      {"latency_s", sc.gps.latency_s},
      {"lever_arm_b_m", vec(d.lever_arm_imu_m)},
      {"lever_arm_config_m", vec(d.lever_arm_config_m)},
      {"sigma_factor", d.receiver.sigma_factor},
      {"fix_spans", fixes},
      {"multipath", multipath},
      {"outages_s", outages},
  };
  json vehicle = {
      {"sideslip_deg_per_mps2", sc.vehicle.sideslip_rad_per_mps2 * kRadToDeg},
      {"roll_deg_per_mps2", sc.vehicle.roll_rad_per_mps2 * kRadToDeg},
      {"pitch_deg_per_mps2", sc.vehicle.pitch_rad_per_mps2 * kRadToDeg},
  };
  const json root = {{"scenario", sc.name}, {"seed", sim.seed}, {"duration_s", sim.duration_s},
                     {"imu", imu},          {"gps", gps},       {"vehicle", vehicle}};
  return root.dump(2) + "\n";
}

}  // namespace navd::sim

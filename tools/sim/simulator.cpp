#include "tools/sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/units.h"
#include "filter/earth.h"
#include "runtime/magnetic_setup.h"
#include "filter/rotation.h"
#include "tools/sim/gps_model.h"
#include "tools/sim/imu_clock.h"
#include "tools/sim/imu_model.h"
#include "tools/sim/mag_model.h"
#include "tools/sim/sim_devices.h"
#include "tools/sim/trajectory.h"

namespace navd::sim {
namespace {

enum Stream : std::uint32_t { kMountStream = 9, kLeverArmStream = 10 };

// A configured level, or the filter's default where the scenario has none
// (a zero noise level would make the filter's covariance singular).
double level_or(double level, double fallback) { return level > 0.0 ? level : fallback; }

// The navd.toml a user writes from the datasheet and an Allan plot
// (scenario [config]): noise, biases and parameter states from there, the
// lever arm as measured (off by the drawn error), the mounting unknown.
void apply_user_config(const Scenario& sc, const DrawnParameters& d, NavdConfig& c) {
  const UserConfigLevels& u = sc.user_config;
  FilterConfig& f = c.filter;
  ImuConfig& i = f.imu;
  i.gyro_arw_rad_per_sqrts = u.gyro_arw_rad_per_sqrts;
  i.accel_vrw_mps_per_sqrts = u.accel_vrw_mps_per_sqrts;
  i.bias_process = BiasProcess::RandomWalk;
  i.gyro_bias_sigma_radps = u.gyro_bias_sigma_radps;
  i.accel_bias_sigma_mps2 = u.accel_bias_sigma_mps2;
  i.gyro_bias_process = u.gyro_bias_process;
  i.accel_bias_process = u.accel_bias_process;
  f.states.accel_scale = f.states.gyro_scale = u.scale_sigma > 0.0;
  f.states.accel_nonorth = f.states.gyro_misalign = u.misalign_sigma > 0.0;
  i.accel_scale_sigma = i.gyro_scale_sigma = level_or(u.scale_sigma, i.accel_scale_sigma);
  i.accel_nonorth_sigma = i.gyro_misalign_sigma = level_or(u.misalign_sigma, i.accel_nonorth_sigma);
  f.gps.lever_arm_b_m = d.lever_arm_config_m;
  f.states.lever_arm = u.lever_arm_sigma_m > 0.0;
  f.gps.lever_arm_sigma_m = level_or(u.lever_arm_sigma_m, f.gps.lever_arm_sigma_m);
  f.states.gps_time_offset = u.time_offset_sigma_s > 0.0;
  f.gps.time_offset_sigma_s = level_or(u.time_offset_sigma_s, f.gps.time_offset_sigma_s);
  f.states.mount = u.mount_sigma_rad > 0.0;
  i.mount_sigma_rad = level_or(u.mount_sigma_rad, i.mount_sigma_rad);
  f.constraints.zupt_sigma_mps = FilterConfig().constraints.zupt_sigma_mps;
}

NavdConfig make_config(const Scenario& sc, const ImuModel& imu, const MagModel& mag,
                       const DrawnParameters& d) {
  NavdConfig c;
  c.source = "navtool sim --scenario " + sc.name;
  FilterConfig& f = c.filter;
  ImuConfig& i = f.imu;
  const ImuLevels& l = sc.imu;
  i.rate_hz = l.rate_hz;
  i.gyro_arw_rad_per_sqrts = level_or(l.gyro_arw_rad_per_sqrts, i.gyro_arw_rad_per_sqrts);
  i.accel_vrw_mps_per_sqrts = level_or(l.accel_vrw_mps_per_sqrts, i.accel_vrw_mps_per_sqrts);
  // Over runs much shorter than tau the Gauss-Markov instability is a random
  // walk of rate sigma sqrt(2/tau) on top of the constant turn-on bias.
  const double rw = std::sqrt(2.0 / l.bias_tau_s);
  i.bias_process = BiasProcess::RandomWalk;
  i.gyro_bias_sigma_radps = level_or(l.gyro_bias_radps, i.gyro_bias_sigma_radps);
  i.accel_bias_sigma_mps2 = level_or(l.accel_bias_mps2, i.accel_bias_sigma_mps2);
  i.gyro_bias_process = level_or(l.gyro_bias_instability_radps * rw, i.gyro_bias_process);
  i.accel_bias_process = level_or(l.accel_bias_instability_mps2 * rw, i.accel_bias_process);
  f.states.accel_scale = l.accel_scale_sigma > 0.0;
  f.states.accel_nonorth = l.accel_nonorth_sigma > 0.0;
  f.states.gyro_scale = l.gyro_scale_sigma > 0.0;
  f.states.gyro_misalign = l.gyro_misalign_sigma > 0.0;
  i.accel_scale_sigma = level_or(l.accel_scale_sigma, i.accel_scale_sigma);
  i.accel_nonorth_sigma = level_or(l.accel_nonorth_sigma, i.accel_nonorth_sigma);
  i.gyro_scale_sigma = level_or(l.gyro_scale_sigma, i.gyro_scale_sigma);
  i.gyro_misalign_sigma = level_or(l.gyro_misalign_sigma, i.gyro_misalign_sigma);
  i.thermal = imu.thermal();
  i.temp_sensor_sigma_C = level_or(sc.temperature.sensor_sigma_C, i.temp_sensor_sigma_C);
  f.states.accel_temp = i.thermal.order > 0 && sc.temperature.warmup_C != 0.0;

  i.sample_timing = sc.mems.timing;
  f.gps.lever_arm_b_m = d.lever_arm_imu_m;
  f.filter.delay_horizon_s = std::max(f.filter.delay_horizon_s, sc.gps.latency_s + 0.1);

  // The simulated van stands perfectly still when it stops.
  f.constraints.zupt_sigma_mps = 1e-4;
  f.mag.mode = sc.mag.enabled ? MagMode::Vector : MagMode::Off;
  f.mag.C_m_b = sc.mag.C_m_b;
  f.mag.soft_iron = mag.soft_iron();
  f.mag.hard_iron_nT = mag.hard_iron_nT();
  // The model error is constant, not white: fused at fuse_rate_hz as white
  // noise it would be believed sqrt(rate * T) times better over a time T.
  // Inflating it by sqrt(rate * 60 s) gives the magnetometer no more weight
  // over a minute at rest (the van's start) than one reading with that error
  // deserves.
  const double correlated = sc.mag.model_error_nT * std::sqrt(f.mag.fuse_rate_hz * 60.0);
  f.mag.sigma_nT = level_or(std::hypot(sc.mag.noise_nT, correlated), f.mag.sigma_nT);
  f.mag_model_name = "wmm2025";
  f.decimal_year = sc.decimal_year;
  if (sc.user_config.present) apply_user_config(sc, d, c);
  return c;
}

// The IMU's mounting (IMU axes to vehicle axes, drawn roll, pitch, yaw) and
// the lever arm in IMU axes and as the user's config has it.
void draw_geometry(const Scenario& sc, std::uint64_t seed, DrawnParameters& d) {
  const Eigen::Vector3d& l_v = sc.gps.lever_arm_b_m;
  d.lever_arm_imu_m = l_v;
  if (sc.mems.mount_sigma_rad > 0.0) {
    Normal rng(seed, kMountStream);
    const Eigen::Vector3d rpy = rng.vector3(sc.mems.mount_sigma_rad);
    d.C_imu_vehicle = euler_to_C_b_n(rpy(0), rpy(1), rpy(2));
    d.lever_arm_imu_m = d.C_imu_vehicle.transpose() * l_v;
  }
  d.lever_arm_config_m = d.lever_arm_imu_m;
  if (sc.user_config.present) {
    // The user measured the lever arm along the vehicle's axes, with an error.
    Normal rng(seed, kLeverArmStream);
    const Eigen::Vector3d dir = Eigen::Vector3d(rng(1.0), rng(1.0), rng(1.0)).normalized();
    d.lever_arm_config_m = l_v + rng.uniform(0.0, sc.user_config.lever_arm_error_m) * dir;
  }
}

// The 4-point Gauss-Legendre rule on [-1, 1]: exact for the motion's
// polynomial pieces up to degree 7 over one sample interval.
constexpr double kGlX[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                            0.8611363115940526};
constexpr double kGlW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                            0.3478548451374538};

// What the part senses for the sample of epoch e: at its instant, or the
// mean over the interval before or after it (IMU axes: the body rotated by
// the mounting).
ImuInput imu_input(const Trajectory& traj, const ImuEpoch& e, const Scenario& sc,
                   const Eigen::Matrix3d& C_i_v) {
  const double T = 1.0 / sc.imu.rate_hz, t = e.t_true_s;
  const auto at = [&](double ts) { return rotated(traj.at(ts), C_i_v); };
  ImuInput in;
  if (sc.mems.timing == SampleTiming::Instant) {
    in = instant_input(at(t));
  } else {
    const double a = sc.mems.timing == SampleTiming::MeanBefore ? t - T : t;
    in.t0_s = a;
    in.t1_s = a + T;
    for (int i = 0; i < 4; ++i) {
      const TruthState st = at(a + 0.5 * T * (1.0 + kGlX[i]));
      in.w_ib_b_radps += 0.5 * kGlW[i] * st.w_ib_b_radps();
      in.f_b_mps2 += 0.5 * kGlW[i] * st.f_b_mps2();
    }
    in.speed_mps = traj.at(t).v_n0_mps.norm();
  }
  in.t_s = t;
  in.stamp_ns = e.stamp_ns;
  return in;
}

template <class Model, class Sample, class Frame>
void sample_sensor(const Trajectory& traj, double rate_hz, double duration_s, Model& model,
                   std::vector<Sample>& out, Frame frame) {
  const std::int64_t end_ns = s_to_ns(duration_s);
  out.reserve(static_cast<std::size_t>(duration_s * rate_hz) + 1);
  for (std::int64_t k = 0;; ++k) {
    const std::int64_t t_ns = epoch_ns(k, rate_hz);
    if (t_ns > end_ns) break;
    out.push_back(model.sample(frame(traj.at(ns_to_s(t_ns)))));
  }
}

}  // namespace

Simulation simulate(const Scenario& scenario, std::uint64_t seed, double duration_s) {
  Simulation sim;
  sim.scenario = scenario;
  sim.seed = seed;
  const Trajectory traj(scenario.motion, scenario.vehicle);
  sim.duration_s = duration_s > 0.0            ? duration_s
                   : scenario.duration_s > 0.0 ? scenario.duration_s
                                               : traj.motion_duration_s();

  FilterConfig reference_cfg;
  reference_cfg.decimal_year = scenario.decimal_year;
  ImuModel imu(scenario.imu, scenario.temperature, scenario.perfect, seed, scenario.mems,
               scenario.vibration);
  DrawnParameters& d = sim.drawn;
  draw_geometry(scenario, seed, d);
  d.turn_on = imu.turn_on();
  d.gyro_g_sensitivity = imu.g_sensitivity();
  if (const Vibration* v = imu.vibration()) {
    d.engine_hz = v->fundamental_hz();
    d.engine_amplitude = v->amplitude();
  }
  d.receiver = draw_receiver_events(scenario.receiver, scenario.gps.rate_hz, sim.duration_s, seed);
  GpsModel gps(scenario.gps, scenario.perfect, seed, scenario.receiver,
               scenario.receiver.any() ? &d.receiver : nullptr);
  MagModel mag(scenario.mag, scenario.perfect, runtime::magnetic_reference(reference_cfg),
               scenario.decimal_year, seed);
  sim.mag_model_error_n_nT = mag.model_error_n_nT();
  sim.config = make_config(scenario, imu, mag, d);
  sim.config.devices = sim_devices(scenario);
  derive_device_settings(sim.config);
  sim.imu_calibration = sim_calibration(scenario, imu.thermal());

  const ImuClock clock = make_imu_clock(scenario.imu.rate_hz, sim.duration_s, scenario.mems, seed);
  d.imu_time_offset_s = clock.offset_s;
  d.imu_dropped = clock.dropped;
  const bool mounted = scenario.mems.mount_sigma_rad > 0.0;
  const auto frame = [&](const TruthState& st) { return mounted ? rotated(st, d.C_imu_vehicle) : st; };
  // The van's IMU: sampled at the instant of its own stamp.
  const bool plain = clock.offset_s == 0.0 && scenario.mems.jitter_s == 0.0 &&
                     scenario.mems.timing == SampleTiming::Instant;

  const std::int64_t end_ns = s_to_ns(sim.duration_s);
  const auto keep_every =
      std::max<std::int64_t>(1, std::llround(scenario.imu.rate_hz / kSensorTruthRate_hz));
  const auto n_imu = static_cast<std::size_t>(sim.duration_s * scenario.imu.rate_hz) + 1;
  sim.imu.reserve(n_imu);
  sim.truth.reserve(n_imu);
  auto next = clock.epochs.begin();
  for (std::int64_t k = 0;; ++k) {
    const std::int64_t t_ns = epoch_ns(k, scenario.imu.rate_hz);
    if (t_ns > end_ns) break;
    const TruthState st = frame(traj.at(ns_to_s(t_ns)));
    if (next != clock.epochs.end() && next->k == k) {
      sim.imu.push_back(imu.sample(plain ? instant_input(st)
                                         : imu_input(traj, *next, scenario, d.C_imu_vehicle)));
      ++next;
    }
    sim.truth.push_back({t_ns, st.r_e_m, st.v_e_mps, Eigen::Quaterniond(st.C_b_e).normalized()});
    if (k % keep_every == 0) sim.sensor_truth.push_back({t_ns, imu.errors(), imu.temperature_C()});
  }
  // The receiver sees the antenna on the vehicle: its lever arm in vehicle axes.
  sample_sensor(traj, d.receiver.rate_hz, sim.duration_s, gps, sim.gps,
                [](const TruthState& st) { return st; });
  const std::vector<std::array<double, 2>>* outage_lists[] = {&scenario.gps.outages_s,
                                                              &d.receiver.outages_s};
  const auto in_outage = [&](const GpsSample& g) {
    const double t = ns_to_s(g.t_ns);
    for (const auto* list : outage_lists)
      for (const auto& o : *list)
        if (t >= o[0] && t < o[1]) return true;
    return false;
  };
  sim.gps.erase(std::remove_if(sim.gps.begin(), sim.gps.end(), in_outage), sim.gps.end());
  if (scenario.mag.enabled) sample_sensor(traj, scenario.mag.rate_hz, sim.duration_s, mag, sim.mag, frame);
  return sim;
}
runtime::RunInputs run_inputs_of(const Simulation& sim) {
  runtime::RunInputs in;
  in.imu = sim.imu;
  in.gps = sim.gps;
  in.mag = sim.mag;
  return in;
}

std::string summary(const Simulation& sim) {
  const Scenario& sc = sim.scenario;
  double path_m = 0.0, max_speed = 0.0, h_min = 1e300, h_max = -1e300;
  for (std::size_t k = 0; k < sim.truth.size(); ++k) {
    if (k > 0) path_m += (sim.truth[k].r_e_m - sim.truth[k - 1].r_e_m).norm();
    max_speed = std::max(max_speed, sim.truth[k].v_e_mps.norm());
    const double h = earth::ecef_to_geodetic(sim.truth[k].r_e_m).h_m;
    h_min = std::min(h_min, h);
    h_max = std::max(h_max, h);
  }
  const Geodetic& o = sc.motion.origin;
  const Eigen::Vector3d& hi = sim.config.filter.mag.hard_iron_nT;
  char imu_levels[300] = "error-free", gps_levels[200] = "error-free",
       mag_levels[200] = "error-free";
  if (!sc.perfect) {
    std::snprintf(
        imu_levels, sizeof imu_levels,
        "gyro bias %.2f deg/h, ARW %.3f deg/sqrt(h), accel bias %.2f mg, VRW %.3f m/s/sqrt(h)",
        sc.imu.gyro_bias_radps / kDegToRad * 3600.0, sc.imu.gyro_arw_rad_per_sqrts / kDegToRad * 60.0,
        sc.imu.accel_bias_mps2 / kMilliG_mps2, sc.imu.accel_vrw_mps_per_sqrts * 60.0);
    std::snprintf(gps_levels, sizeof gps_levels, "sigma %.3f/%.3f m, %.3f m/s",
                  sc.gps.sigma_horizontal_m, sc.gps.sigma_vertical_m, sc.gps.sigma_velocity_mps);
    std::snprintf(mag_levels, sizeof mag_levels,
                  "hard iron [%.0f %.0f %.0f] nT, noise %.0f nT, model error %.0f nT", hi.x(),
                  hi.y(), hi.z(), sc.mag.noise_nT, sc.mag.model_error_nT);
    // The rough effects are drawn: truth_params.json has them.
    if (sc.receiver.any()) {
      std::snprintf(gps_levels, sizeof gps_levels,
                    "a real receiver: %zu fix spans, %zu multipath jumps, %zu outages drawn",
                    sim.drawn.receiver.fixes.size(), sim.drawn.receiver.multipath.size(),
                    sim.drawn.receiver.outages_s.size());
    }
    if (sc.mems.time_offset_max_s > 0.0 || sc.vibration.any()) {
      const std::size_t n = std::strlen(imu_levels);
      std::snprintf(imu_levels + n, sizeof imu_levels - n, "; time offset %+.3f s, %zu samples dropped",
                    sim.drawn.imu_time_offset_s, sim.drawn.imu_dropped);
    }
  }
  if (!sc.mag.enabled) std::snprintf(mag_levels, sizeof mag_levels, "none");
  char buf[1600];
  std::snprintf(
      buf, sizeof buf,
      "Simulated scenario '%s' with seed %llu: %.1f s at %.4f N %.4f E %.1f m (year %.2f); "
      "path %.0f m, top speed %.1f m/s, height range %.2f m. IMU %zu samples at %.0f Hz (%s, "
      "temperature %.1f -> %.1f C); GPS %zu fixes at %.0f Hz (lever arm [%.2f %.2f %.2f] m, %s, "
      "latency %.3f s); magnetometer %zu samples at %.0f Hz (%s).",
      sc.name.c_str(), static_cast<unsigned long long>(sim.seed), sim.duration_s, o.lat_rad / kDegToRad,
      o.lon_rad / kDegToRad, o.h_m, sc.decimal_year, path_m, max_speed, h_max - h_min, sim.imu.size(),
      sc.imu.rate_hz, imu_levels, sim.sensor_truth.front().temp_a_C.x(),
      sim.sensor_truth.back().temp_a_C.x(), sim.gps.size(), sim.drawn.receiver.rate_hz,
      sc.gps.lever_arm_b_m.x(), sc.gps.lever_arm_b_m.y(), sc.gps.lever_arm_b_m.z(), gps_levels,
      sc.gps.latency_s, sim.mag.size(), sc.mag.rate_hz, mag_levels);
  return buf;
}

}  // namespace navd::sim

#include "tools/sim/scenario.h"

#include <toml++/toml.h>

#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/units.h"
#include "filter/rotation.h"
#include "tools/sim/builtin_scenarios.h"

namespace navd::sim {
namespace {

// Reads the keys of one table, remembering which were used, so that every
// key left over (a typo, a key of another section) is reported as unknown.
class TableReader {
 public:
  TableReader(const toml::table& t, std::string prefix, const std::string& source)
      : t_(t), prefix_(std::move(prefix)), source_(source) {}

  [[noreturn]] void fail(const toml::node* n, const std::string& key,
                         const std::string& why) const {
    const auto line = n ? n->source().begin.line : t_.source().begin.line;
    throw std::runtime_error(source_ + ":" + std::to_string(line) + ": " + prefix_ + key + ": " +
                             why);
  }

  const toml::node* get(const std::string& key) {
    used_.insert(key);
    return t_.get(key);
  }

  double number(const std::string& key, double def) {
    const toml::node* n = get(key);
    if (!n) return def;
    if (!n->is_number()) fail(n, key, "expected a number");
    const double v = n->value<double>().value();
    if (!std::isfinite(v)) fail(n, key, "expected a finite number");
    return v;
  }

  double non_negative(const std::string& key, double def) {
    const double v = number(key, def);
    if (v < 0.0) fail(t_.get(key), key, "must not be negative");
    return v;
  }

  double positive(const std::string& key, double def) {
    const double v = number(key, def);
    if (!(v > 0.0)) fail(t_.get(key), key, "must be positive");
    return v;
  }

  bool boolean(const std::string& key, bool def) {
    const toml::node* n = get(key);
    if (!n) return def;
    if (!n->is_boolean()) fail(n, key, "expected true or false");
    return n->value<bool>().value();
  }

  std::string string(const std::string& key, const std::string& def) {
    const toml::node* n = get(key);
    if (!n) return def;
    if (!n->is_string()) fail(n, key, "expected a string");
    return n->value<std::string>().value();
  }

  Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& def) {
    const toml::node* n = get(key);
    if (!n) return def;
    return as_vector3(n, key);
  }

  /// [lo, hi] with 0 <= lo <= hi.
  std::array<double, 2> range2(const std::string& key, const std::array<double, 2>& def) {
    const toml::node* n = get(key);
    if (!n) return def;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2 || !a->get(0)->is_number() || !a->get(1)->is_number())
      fail(n, key, "expected [low, high]");
    const std::array<double, 2> v{a->get(0)->value<double>().value(), a->get(1)->value<double>().value()};
    if (!(v[0] >= 0.0 && v[1] >= v[0])) fail(n, key, "needs 0 <= low <= high");
    return v;
  }

  /// Three non-negative numbers (one per RTK fixed, float, single).
  std::array<double, 3> triple(const std::string& key, const std::array<double, 3>& def) {
    const Eigen::Vector3d v = vector3(key, Eigen::Vector3d(def[0], def[1], def[2]));
    if ((v.array() < 0.0).any()) fail(t_.get(key), key, "must not be negative");
    return {v(0), v(1), v(2)};
  }

  Eigen::Matrix3d matrix3(const std::string& key, const Eigen::Matrix3d& def) {
    const toml::node* n = get(key);
    if (!n) return def;
    const toml::array* rows = n->as_array();
    if (!rows || rows->size() != 3) fail(n, key, "expected three rows of three numbers");
    Eigen::Matrix3d M;
    for (int i = 0; i < 3; ++i) M.row(i) = as_vector3(rows->get(i), key).transpose();
    return M;
  }

  /// An array of [start, end] pairs with 0 <= start < end (seconds).
  std::vector<std::array<double, 2>> intervals(const std::string& key) {
    std::vector<std::array<double, 2>> out;
    const toml::node* n = get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(n, key, "expected an array of [start, end] pairs");
    for (const toml::node& e : *a) {
      const toml::array* pair = e.as_array();
      if (!pair || pair->size() != 2 || !pair->get(0)->is_number() || !pair->get(1)->is_number())
        fail(&e, key, "expected an array of [start, end] pairs");
      const double t0 = pair->get(0)->value<double>().value(), t1 = pair->get(1)->value<double>().value();
      if (!(t0 >= 0.0 && t1 > t0)) fail(&e, key, "each pair needs 0 <= start < end");
      out.push_back({t0, t1});
    }
    return out;
  }

  const toml::table* table(const std::string& key) {
    const toml::node* n = get(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(n, key, "expected a table [" + prefix_ + key + "]");
    return n->as_table();
  }

  /// Throws for the first key of the table that was never asked for.
  void finish() const {
    for (const auto& [k, n] : t_) {
      const std::string key(k.str());
      if (!used_.count(key)) fail(&n, key, "unknown key");
    }
  }

 private:
  Eigen::Vector3d as_vector3(const toml::node* n, const std::string& key) const {
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) fail(n, key, "expected an array of three numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      const toml::node* e = a->get(i);
      if (!e->is_number()) fail(e, key, "expected an array of three numbers");
      v(i) = e->value<double>().value();
    }
    return v;
  }

  const toml::table& t_;
  std::string prefix_;
  const std::string& source_;
  std::set<std::string> used_;
};

void read_site(TableReader r, Scenario& s) {
  Geodetic& o = s.motion.origin;
  o.lat_rad = r.number("lat_deg", o.lat_rad / kDegToRad) * kDegToRad;
  o.lon_rad = r.number("lon_deg", o.lon_rad / kDegToRad) * kDegToRad;
  o.h_m = r.number("h_m", o.h_m);
  if (std::abs(o.lat_rad) > 89.0 * kDegToRad) r.fail(nullptr, "lat_deg", "must lie within +-89 deg");
  s.motion.initial_yaw_rad = r.number("initial_yaw_deg", s.motion.initial_yaw_rad / kDegToRad) * kDegToRad;
  r.finish();
}

void read_mems(TableReader& r, MemsLevels& m) {
  const std::string model = r.string("bias_instability_model", m.flicker_bias ? "flicker" : "gauss_markov");
  if (model != "flicker" && model != "gauss_markov")
    r.fail(nullptr, "bias_instability_model", "must be gauss_markov or flicker");
  m.flicker_bias = model == "flicker";
  constexpr double kDegPerSPerG = kDegToRad / kG0_mps2;
  m.gyro_g_sensitivity_radps_per_mps2 =
      r.non_negative("gyro_g_sensitivity_deg_per_s_per_g", m.gyro_g_sensitivity_radps_per_mps2 / kDegPerSPerG) *
      kDegPerSPerG;
  m.mount_sigma_rad = r.non_negative("mount_sigma_deg", m.mount_sigma_rad / kDegToRad) * kDegToRad;
  m.time_offset_max_s = r.non_negative("time_offset_max_s", m.time_offset_max_s);
  m.jitter_s = r.non_negative("jitter_s", m.jitter_s);
  m.drop_probability = r.non_negative("drop_probability", m.drop_probability);
  if (m.drop_probability >= 0.5) r.fail(nullptr, "drop_probability", "must be below 0.5");
  const std::string data = r.string("data", m.increments ? "increment" : "rate");
  if (data != "rate" && data != "increment") r.fail(nullptr, "data", "must be rate or increment");
  m.increments = data == "increment";
  try {
    m.timing = parse_sample_timing(r.string("sample_timing", to_string(m.timing)));
  } catch (const std::invalid_argument&) {
    r.fail(nullptr, "sample_timing", "must be instant, mean_before or mean_after");
  }
}

void read_vibration(TableReader r, VibrationLevels& v) {
  constexpr double kDegPerSqrtH = kDegToRad / 60.0;
  v.engine_hz = r.range2("engine_hz", v.engine_hz);
  v.engine_gyro_rad_per_sqrts = r.non_negative("engine_gyro_deg_per_sqrt_h", v.engine_gyro_rad_per_sqrts / kDegPerSqrtH) * kDegPerSqrtH;
  v.engine_accel_mps_per_sqrts = r.non_negative("engine_accel_mps_per_sqrt_h", v.engine_accel_mps_per_sqrts * 60.0) / 60.0;
  v.road_gyro_rad_per_sqrts = r.non_negative("road_gyro_deg_per_sqrt_h", v.road_gyro_rad_per_sqrts / kDegPerSqrtH) * kDegPerSqrtH;
  v.road_accel_mps_per_sqrts = r.non_negative("road_accel_mps_per_sqrt_h", v.road_accel_mps_per_sqrts * 60.0) / 60.0;
  v.road_ref_speed_mps = r.positive("road_ref_speed_mps", v.road_ref_speed_mps);
  if ((v.engine_gyro_rad_per_sqrts > 0.0 || v.engine_accel_mps_per_sqrts > 0.0) && !(v.engine_hz[0] > 0.0))
    r.fail(nullptr, "engine_hz", "must be given (and positive) with an engine level");
  r.finish();
}

void read_vehicle(TableReader r, VehicleLevels& v) {
  v.sideslip_rad_per_mps2 = r.number("sideslip_deg_per_mps2", v.sideslip_rad_per_mps2 / kDegToRad) * kDegToRad;
  v.roll_rad_per_mps2 = r.number("roll_deg_per_mps2", v.roll_rad_per_mps2 / kDegToRad) * kDegToRad;
  v.pitch_rad_per_mps2 = r.number("pitch_deg_per_mps2", v.pitch_rad_per_mps2 / kDegToRad) * kDegToRad;
  r.finish();
}

void read_user_config(TableReader r, UserConfigLevels& c) {
  constexpr double kDegPerSqrtH = kDegToRad / 60.0, kDegPerH = kDegToRad / 3600.0;
  c.present = true;
  c.gyro_arw_rad_per_sqrts = r.positive("gyro_arw_deg_per_sqrt_h", 0.3) * kDegPerSqrtH;
  c.accel_vrw_mps_per_sqrts = r.positive("accel_vrw_mps_per_sqrt_h", 0.06) / 60.0;
  c.gyro_bias_sigma_radps = r.positive("gyro_bias_sigma_deg_per_h", 1800.0) * kDegPerH;
  c.accel_bias_sigma_mps2 = r.positive("accel_bias_sigma_mg", 20.0) * kMilliG_mps2;
  // Random walks: deg/h/sqrt(h) and mg/sqrt(h).
  c.gyro_bias_process = r.positive("gyro_bias_process_deg_per_h", 10.0) * kDegPerH / 60.0;
  c.accel_bias_process = r.positive("accel_bias_process_mg", 0.1) * kMilliG_mps2 / 60.0;
  c.scale_sigma = r.non_negative("scale_sigma_ppm", 0.0) * 1e-6;
  c.misalign_sigma = r.non_negative("misalign_sigma_urad", 0.0) * 1e-6;
  c.lever_arm_error_m = r.non_negative("lever_arm_error_m", 0.0);
  c.lever_arm_sigma_m = r.non_negative("lever_arm_sigma_m", 0.0);
  c.time_offset_sigma_s = r.non_negative("time_offset_sigma_s", 0.0);
  c.mount_sigma_rad = r.non_negative("mount_sigma_deg", 0.0) * kDegToRad;
  r.finish();
}

void read_imu(TableReader r, const std::string& source, ImuLevels& m, TemperatureLevels& tl,
              MemsLevels& ms, VibrationLevels& v) {
  constexpr double kDegPerH = kDegToRad / 3600.0;
  m.rate_hz = r.positive("rate_hz", m.rate_hz);
  m.gyro_bias_radps =
      r.non_negative("gyro_bias_deg_per_h", m.gyro_bias_radps / kDegPerH) * kDegPerH;
  m.accel_bias_mps2 = r.non_negative("accel_bias_mg", m.accel_bias_mps2 / 1e-3 / kG0_mps2) * 1e-3 * kG0_mps2;
  m.gyro_bias_instability_radps =
      r.non_negative("gyro_bias_instability_deg_per_h", m.gyro_bias_instability_radps / kDegPerH) *
      kDegPerH;
  m.accel_bias_instability_mps2 =
      r.non_negative("accel_bias_instability_mg", m.accel_bias_instability_mps2 / 1e-3 / kG0_mps2) *
      1e-3 * kG0_mps2;
  m.bias_tau_s = r.positive("bias_tau_s", m.bias_tau_s);
  m.gyro_arw_rad_per_sqrts =
      r.non_negative("gyro_arw_deg_per_sqrt_h", m.gyro_arw_rad_per_sqrts / kDegToRad * 60.0) * kDegToRad /
      60.0;
  m.accel_vrw_mps_per_sqrts =
      r.non_negative("accel_vrw_mps_per_sqrt_h", m.accel_vrw_mps_per_sqrts * 60.0) / 60.0;
  m.accel_scale_sigma = r.non_negative("accel_scale_ppm", m.accel_scale_sigma * 1e6) * 1e-6;
  m.accel_nonorth_sigma = r.non_negative("accel_nonorth_urad", m.accel_nonorth_sigma * 1e6) * 1e-6;
  m.gyro_scale_sigma = r.non_negative("gyro_scale_ppm", m.gyro_scale_sigma * 1e6) * 1e-6;
  m.gyro_misalign_sigma = r.non_negative("gyro_misalign_urad", m.gyro_misalign_sigma * 1e6) * 1e-6;
  read_mems(r, ms);
  if (const toml::table* t = r.table("vibration")) read_vibration(TableReader(*t, "imu.vibration.", source), v);
  if (const toml::table* t = r.table("temperature")) {
    TableReader tr(*t, "imu.temperature.", source);
    tl.initial_C = tr.number("initial_C", tl.initial_C);
    tl.warmup_C = tr.number("warmup_C", tl.warmup_C);
    tl.warmup_tau_s = tr.positive("warmup_tau_s", tl.warmup_tau_s);
    tl.sensor_sigma_C = tr.non_negative("sensor_sigma_C", tl.sensor_sigma_C);
    tl.reference_C = tr.number("reference_C", tl.reference_C);
    tl.accel_coeff = tr.matrix3("accel_coeff_mps2", tl.accel_coeff);
    tr.finish();
  }
  r.finish();
}

void read_receiver(TableReader& r, const std::string& source, ReceiverLevels& x) {
  x.rate_choices_hz = r.range2("rate_choices_hz", x.rate_choices_hz);
  x.sigma_spread = r.non_negative("sigma_spread", x.sigma_spread);
  if (x.sigma_spread >= 1.0) r.fail(nullptr, "sigma_spread", "must be below 1");
  x.reported_velocity_mps = r.non_negative("reported_sigma_velocity_mps", x.reported_velocity_mps);
  x.multipath_per_h = r.non_negative("multipath_per_h", x.multipath_per_h);
  x.multipath_m = r.range2("multipath_m", x.multipath_m);
  if (!(x.multipath_m[0] > 0.0)) r.fail(nullptr, "multipath_m", "must be positive (log-uniform sizes)");
  x.multipath_s = r.range2("multipath_s", x.multipath_s);
  x.outages_per_h = r.non_negative("outages_per_h", x.outages_per_h);
  x.outage_s = r.range2("outage_s", x.outage_s);
  if (const toml::table* t = r.table("rtk")) {
    TableReader tr(*t, "gps.rtk.", source);
    x.fix_switching = true;
    x.mean_duration_s = tr.triple("mean_duration_s", x.mean_duration_s);
    for (const double d : x.mean_duration_s)
      if (!(d > 0.0)) tr.fail(nullptr, "mean_duration_s", "must be positive");
    x.sigma_horizontal_m = tr.triple("sigma_horizontal_m", x.sigma_horizontal_m);
    x.reported_horizontal_m = tr.triple("reported_horizontal_m", x.reported_horizontal_m);
    for (const double d : x.reported_horizontal_m)
      if (!(d > 0.0)) tr.fail(nullptr, "reported_horizontal_m", "must be positive");
    tr.finish();
  }
}

void read_gps(TableReader r, const std::string& source, GpsLevels& g, ReceiverLevels& x) {
  g.rate_hz = r.positive("rate_hz", g.rate_hz);
  g.lever_arm_b_m = r.vector3("lever_arm_b_m", g.lever_arm_b_m);
  g.sigma_horizontal_m = r.non_negative("sigma_horizontal_m", g.sigma_horizontal_m);
  g.sigma_vertical_m = r.non_negative("sigma_vertical_m", g.sigma_vertical_m);
  g.sigma_velocity_mps = r.non_negative("sigma_velocity_mps", g.sigma_velocity_mps);
  g.latency_s = r.non_negative("latency_s", g.latency_s);
  g.outages_s = r.intervals("outages_s");
  const double fix = r.number("fix", g.fix);
  if (fix != 1 && fix != 2 && fix != 4 && fix != 5) r.fail(nullptr, "fix", "must be 1, 2, 4 or 5");
  g.fix = static_cast<int>(fix);
  read_receiver(r, source, x);
  r.finish();
}

void read_mag(TableReader r, MagLevels& m) {
  m.enabled = r.boolean("enabled", m.enabled);
  m.rate_hz = r.positive("rate_hz", m.rate_hz);
  const Eigen::Vector3d rpy =
      r.vector3("mag_to_body_rpy_deg", C_b_n_to_euler(m.C_m_b) / kDegToRad) * kDegToRad;
  m.C_m_b = euler_to_C_b_n(rpy(0), rpy(1), rpy(2));
  m.hard_iron_nT = r.vector3("hard_iron_nT", m.hard_iron_nT);
  m.soft_iron = r.matrix3("soft_iron", m.soft_iron);
  if (std::abs(m.soft_iron.determinant()) < 0.1) {
    r.fail(nullptr, "soft_iron", "is (nearly) singular: determinant below 0.1");
  }
  m.noise_nT = r.non_negative("noise_nT", m.noise_nT);
  m.model_error_nT = r.non_negative("model_error_nT", m.model_error_nT);
  r.finish();
}

void read_raw(TableReader r, RawLevels& w) {
  w.enabled = r.boolean("enabled", w.enabled);
  try {
    w.gps_protocol = drv::gps::parse_protocol(
        r.string("gps_protocol", drv::gps::protocol_name(w.gps_protocol)).c_str());
    if (w.gps_protocol == drv::gps::GpsProtocol::Auto)
      throw std::invalid_argument("auto is not a receiver's protocol");
  } catch (const std::invalid_argument& e) {
    r.fail(nullptr, "gps_protocol", std::string("must be nmea, ubx or novatel (") + e.what() + ")");
  }
  const std::string imu = r.string("imu_transport", w.imu_can ? "can" : "modbus");
  if (imu != "modbus" && imu != "can") r.fail(nullptr, "imu_transport", "must be modbus or can");
  w.imu_can = imu == "can";
  try {
    w.mag_frames = drv::parse_transport(r.string("mag_frames", "serial"));
  } catch (const drv::MagConfigError& e) {
    r.fail(nullptr, "mag_frames", "must be serial, modbus or can");
  }
  w.data_ready = r.boolean("data_ready", w.data_ready);
  w.pps = r.boolean("pps", w.pps);
  r.finish();
}

// Reads the [[segment]] list; a target left out keeps the previous segment's.
std::vector<Segment> read_segments(const toml::node* list, const std::string& source) {
  const toml::array* a = list->as_array();
  if (!a || !a->is_array_of_tables()) {
    throw std::runtime_error(source + ":" + std::to_string(list->source().begin.line) +
                             ": segment: expected [[segment]] tables");
  }
  std::vector<Segment> out;
  Segment prev;
  for (std::size_t i = 0; i < a->size(); ++i) {
    TableReader r(*a->get(i)->as_table(), "segment[" + std::to_string(i + 1) + "].", source);
    Segment s = prev;
    s.duration_s = r.positive("duration_s", 0.0);
    s.ramp_s = r.positive("ramp_s", std::min(2.0, 0.5 * s.duration_s));
    if (s.ramp_s > 0.5 * s.duration_s) r.fail(nullptr, "ramp_s", "must not exceed duration_s / 2");
    s.speed_mps = r.non_negative("speed_mps", prev.speed_mps);
    s.yaw_change_rad = r.number("yaw_change_deg", 0.0) * kDegToRad;
    s.grade_rad = r.number("grade_deg", prev.grade_rad / kDegToRad) * kDegToRad;
    s.pitch_rad = r.number("pitch_deg", prev.pitch_rad / kDegToRad) * kDegToRad;
    s.roll_rad = r.number("roll_deg", prev.roll_rad / kDegToRad) * kDegToRad;
    const std::pair<const char*, double> angles[] = {
        {"grade_deg", s.grade_rad}, {"pitch_deg", s.pitch_rad}, {"roll_deg", s.roll_rad}};
    for (const auto& [key, angle] : angles) {
      if (std::abs(angle) > 80.0 * kDegToRad) r.fail(nullptr, key, "must stay within +-80 deg");
    }
    s.label = r.string("label", "");
    r.finish();
    out.push_back(s);
    prev = s;
  }
  return out;
}

const BuiltinScenario* find_builtin(const std::string& name) {
  for (const auto& b : builtin_scenarios()) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

Scenario parse(std::string_view text, const std::string& source, bool allow_motion_ref) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw std::runtime_error(source + ":" + std::to_string(e.source().begin.line) + ": " +
                             std::string(e.description()));
  }
  Scenario s;
  s.motion.origin = {52.0 * kDegToRad, 4.37 * kDegToRad, 45.0};
  TableReader r(root, "", source);
  s.name = r.string("name", "");
  s.description = r.string("description", "");
  s.duration_s = r.non_negative("duration_s", 0.0);
  s.decimal_year = r.number("decimal_year", s.decimal_year);
  s.perfect = r.boolean("perfect", false);
  if (const toml::table* t = r.table("site")) read_site(TableReader(*t, "site.", source), s);
  if (const toml::table* t = r.table("imu"))
    read_imu(TableReader(*t, "imu.", source), source, s.imu, s.temperature, s.mems, s.vibration);
  if (const toml::table* t = r.table("gps"))
    read_gps(TableReader(*t, "gps.", source), source, s.gps, s.receiver);
  if (const toml::table* t = r.table("vehicle")) read_vehicle(TableReader(*t, "vehicle.", source), s.vehicle);
  if (const toml::table* t = r.table("config")) read_user_config(TableReader(*t, "config.", source), s.user_config);
  if (const toml::table* t = r.table("mag")) read_mag(TableReader(*t, "mag.", source), s.mag);
  if (const toml::table* t = r.table("raw")) read_raw(TableReader(*t, "raw.", source), s.raw);

  const std::string motion_ref = r.string("motion", "");
  const toml::node* segments = r.get("segment");
  if (!motion_ref.empty()) {
    const BuiltinScenario* b = allow_motion_ref ? find_builtin(motion_ref) : nullptr;
    if (!b)
      r.fail(root.get("motion"), "motion", "not a built-in scenario without its own `motion` key");
    if (segments)
      r.fail(segments, "motion", "give either `motion` or [[segment]] tables, not both");
    const Scenario base = parse(b->text, "builtin:" + b->name, false);
    s.motion.segments = base.motion.segments;
    if (!root.get("site") || !root["site"]["initial_yaw_deg"]) {
      s.motion.initial_yaw_rad = base.motion.initial_yaw_rad;
    }
  } else if (segments) {
    s.motion.segments = read_segments(segments, source);
  } else {
    r.fail(nullptr, "segment", "the scenario has no motion: add [[segment]] tables or `motion`");
  }
  r.finish();
  if (s.name.empty()) s.name = source;
  return s;
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& source) {
  return parse(text, source, true);
}

Scenario load_scenario(const std::string& name_or_path) {
  if (const BuiltinScenario* b = find_builtin(name_or_path)) {
    return parse_scenario(b->text, "builtin:" + b->name);
  }
  std::ifstream in(name_or_path, std::ios::binary);
  if (!in) {
    std::string names;
    for (const auto& n : builtin_scenario_names()) names += (names.empty() ? "" : ", ") + n;
    throw std::runtime_error("scenario '" + name_or_path + "': neither a built-in scenario (" +
                             names + ") nor a readable file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), name_or_path);
}

void use_trajectory(Scenario& scenario, const std::string& name_or_path) {
  const Scenario other = load_scenario(name_or_path);
  scenario.motion.segments = other.motion.segments;
  scenario.motion.initial_yaw_rad = other.motion.initial_yaw_rad;
  scenario.duration_s = other.duration_s;
}

std::vector<std::string> builtin_scenario_names() {
  std::vector<std::string> names;
  for (const auto& b : builtin_scenarios()) names.push_back(b.name);
  return names;
}

}  // namespace navd::sim

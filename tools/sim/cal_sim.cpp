#include "tools/sim/cal_sim.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/units.h"
#include "drivers/imu/calibration_file.h"
#include "filter/earth.h"
#include "filter/rotation.h"
#include "geodesy/wgs84.h"
#include "runtime/magnetic_setup.h"
#include "tools/sim/random.h"
#include "tools/sim/scenario.h"

namespace navd::sim {
namespace {

enum Stream : std::uint32_t { kAttitudeStream = 11, kNoiseStream = 12, kPoseStream = 13 };

constexpr double kArcmin = M_PI / 180.0 / 60.0;
constexpr double kAttitudeSigma_rad = 0.25 * kArcmin;
constexpr double kNoise_V = 100e-6;

// A CSV file written row by row with enough digits for 1 uV and 1e-12 relative.
class Csv {
 public:
  Csv(const std::string& path, const std::string& header) : out_(path) {
    if (!out_) throw std::runtime_error(path + ": cannot write");
    out_ << std::setprecision(12) << header << '\n';
  }
  template <class... T>
  void row(const T&... v) {
    int i = 0;
    ((out_ << (i++ ? "," : "") << v), ...);
    out_ << '\n';
  }

 private:
  std::ofstream out_;
};

// Normal gravity (NED, m/s^2) at the site.
Eigen::Vector3d gravity_n(const Geodetic& site) {
  return earth::C_n_e(site.lat_rad, site.lon_rad).transpose() *
         earth::gravity_e(earth::geodetic_to_ecef(site));
}

drv::AxisFit fit(std::vector<double> c) {
  drv::AxisFit f;
  f.covariance =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(c.size()), static_cast<Eigen::Index>(c.size()));
  f.c = std::move(c);
  return f;
}

drv::TriadPolynomial accel_poly(const drv::ImuCalibration& c) {
  return drv::TriadPolynomial(c.accel, drv::kAccelTerms);
}
drv::TriadPolynomial gyro_poly(const drv::ImuCalibration& c) {
  return drv::TriadPolynomial(c.gyro, drv::kGyroTerms);
}

Eigen::Vector3d volts(const drv::TriadPolynomial& p, const Eigen::Vector3d& physical) {
  Eigen::Vector3d v;
  if (!p.inverse(physical, v)) throw std::logic_error("simulated calibration: no inverse");
  return v;
}

// Gravity directions spread over the sphere (a Fibonacci lattice, turned by
// `twist` so that check positions differ), as table roll and pitch (rad).
std::vector<Eigen::Vector2d> tilt_positions(int n, double twist) {
  std::vector<Eigen::Vector2d> rp;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / n;
    const double a = golden * k + twist;
    const Eigen::Vector3d d(std::sqrt(1 - z * z) * std::cos(a), std::sqrt(1 - z * z) * std::sin(a), z);
    // f_b / |f| = (sin th, -sin ph cos th, -cos ph cos th)
    rp.emplace_back(std::atan2(-d.y(), -d.z()), std::asin(d.x()));
  }
  return rp;
}

void write_tilt(const std::string& path, const drv::ImuCalibration& cal, int positions, int samples,
                double twist, std::uint64_t seed, bool truth) {
  const drv::TriadPolynomial p = accel_poly(cal);
  Normal att(seed, kAttitudeStream), noise(seed, kNoiseStream);
  Csv out(path, std::string("roll_deg,pitch_deg,v_ax_V,v_ay_V,v_az_V") +
                    (truth ? ",true_f_x_mps2,true_f_y_mps2,true_f_z_mps2" : ""));
  const Geodetic site = calibration_site();
  for (const Eigen::Vector2d& rp : tilt_positions(positions, twist)) {
    // The table is set to whole hundredths of a degree; it is off by its accuracy.
    const double roll_deg = std::round(rp.x() * kRadToDeg * 100.0) / 100.0;
    const double pitch_deg = std::round(rp.y() * kRadToDeg * 100.0) / 100.0;
    const double roll = roll_deg * kDegToRad + att(kAttitudeSigma_rad);
    const double pitch = pitch_deg * kDegToRad + att(kAttitudeSigma_rad);
    const Eigen::Matrix3d C_b_n = euler_to_C_b_n(roll, pitch, 0.0);
    const Eigen::Vector3d f = C_b_n.transpose() * -gravity_n(site);
    const Eigen::Vector3d v0 = volts(p, f);
    for (int s = 0; s < samples; ++s) {
      const Eigen::Vector3d v = v0 + noise.vector3(kNoise_V);
      if (truth)
        out.row(roll_deg, pitch_deg, v.x(), v.y(), v.z(), f.x(), f.y(), f.z());
      else
        out.row(roll_deg, pitch_deg, v.x(), v.y(), v.z());
    }
  }
}

void write_turn(const std::string& path, const drv::ImuCalibration& cal, const std::vector<double>& rates_dps,
                int samples, std::uint64_t seed, bool truth) {
  const drv::TriadPolynomial p = gyro_poly(cal);
  Normal noise(seed, kNoiseStream);
  Csv out(path, std::string("axis,rate_dps,v_gx_V,v_gy_V,v_gz_V") +
                    (truth ? ",true_w_x_radps,true_w_y_radps,true_w_z_radps" : ""));
  const double lat = calibration_site().lat_rad;
  const double w_up = earth::kOmega_ie_radps * std::sin(lat);
  const double w_h = earth::kOmega_ie_radps * std::cos(lat);
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    for (const double r : rates_dps)
      for (int s = 0; s < samples; ++s) {
        // The horizontal Earth rate turns with the table: samples spread over
        // whole turns; at rest the table faces 30 deg + 40 deg per axis.
        const double az = r != 0.0 ? 2.0 * M_PI * s / samples : (30.0 + 40.0 * a) * kDegToRad;
        Eigen::Vector3d w;
        w(a) = r * kDegToRad + w_up;
        w((a + 1) % 3) = w_h * std::cos(az);
        w((a + 2) % 3) = w_h * std::sin(az);
        const Eigen::Vector3d v = volts(p, w) + noise.vector3(kNoise_V);
        if (truth)
          out.row(axes[a], r, v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
        else
          out.row(axes[a], r, v.x(), v.y(), v.z());
      }
}

// Three chamber cycles -40..+40 C at 1 Hz; the sensor follows the measured
// temperature with a 120 s lag, which shows as hysteresis.
void write_thermal(const std::string& path, const drv::ImuCalibration& cal, std::uint64_t seed) {
  const drv::TriadPolynomial pa = accel_poly(cal), pg = gyro_poly(cal);
  Normal noise(seed, kNoiseStream);
  Csv out(path, "t_s,temp_C,v_ax_V,v_ay_V,v_az_V,v_gx_V,v_gy_V,v_gz_V");
  const Geodetic site = calibration_site();
  const Eigen::Vector3d f = -gravity_n(site);  // level, facing north
  const Eigen::Vector3d w(earth::kOmega_ie_radps * std::cos(site.lat_rad), 0.0,
                          -earth::kOmega_ie_radps * std::sin(site.lat_rad));
  constexpr double kRamp_s = 3000.0, kHold_s = 600.0, kTau_s = 120.0;
  const double period = 2.0 * (kRamp_s + kHold_s);
  double T_sensor = -40.0;
  for (int k = 0; k < static_cast<int>(3 * period); ++k) {
    const double t = k, ph = std::fmod(t, period);
    const double T = ph < kRamp_s                 ? -40.0 + 80.0 * ph / kRamp_s
                     : ph < kRamp_s + kHold_s     ? 40.0
                     : ph < 2 * kRamp_s + kHold_s ? 40.0 - 80.0 * (ph - kRamp_s - kHold_s) / kRamp_s
                                                  : -40.0;
    T_sensor += (T - T_sensor) * (1.0 - std::exp(-1.0 / kTau_s));
    const Eigen::Vector3d Ts = Eigen::Vector3d::Constant(T_sensor);
    const Eigen::Vector3d va = volts(pa, f + cal.accel_thermal.bias(Ts)) + noise.vector3(kNoise_V);
    const Eigen::Vector3d vg = volts(pg, w + cal.gyro_thermal.bias(Ts)) + noise.vector3(kNoise_V);
    out.row(t, T + noise(0.05), va.x(), va.y(), va.z(), vg.x(), vg.y(), vg.z());
  }
}

using Attitude = std::function<Eigen::Vector3d(int k)>;  // roll, pitch, heading (rad) of sample k

void write_mag(const std::string& path, int n, double rate_hz, const Attitude& attitude, std::uint64_t seed,
               bool truth) {
  const MagLevels mag;  // the van's distortion (scenario.h defaults)
  const MagneticReference ref = runtime::load_magnetic_model("wmm2025");
  const Eigen::Vector3d B_n = ref.field_n_nT(calibration_site(), calibration_decimal_year());
  Normal noise(seed, kNoiseStream);
  Csv out(path, std::string("t_s,mag_x_nT,mag_y_nT,mag_z_nT,roll_deg,pitch_deg,heading_deg") +
                    (truth ? ",true_B_x_nT,true_B_y_nT,true_B_z_nT" : ""));
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d a = attitude(k);
    const Eigen::Vector3d B_b = euler_to_C_b_n(a.x(), a.y(), a.z()).transpose() * B_n;
    const Eigen::Vector3d m = mag.soft_iron * B_b + mag.hard_iron_nT + noise.vector3(mag.noise_nT);
    const Eigen::Vector3d d = a * kRadToDeg;
    if (truth)
      out.row(k / rate_hz, m.x(), m.y(), m.z(), d.x(), d.y(), d.z(), B_b.x(), B_b.y(), B_b.z());
    else
      out.row(k / rate_hz, m.x(), m.y(), m.z(), d.x(), d.y(), d.z());
  }
}

// Uniformly distributed attitudes (random unit quaternions).
Attitude random_attitudes(std::uint64_t seed) {
  auto rng = std::make_shared<Normal>(seed, kPoseStream);
  return [rng](int) {
    Eigen::Quaterniond q(Eigen::Vector4d((*rng)(1.0), (*rng)(1.0), (*rng)(1.0), (*rng)(1.0)).normalized());
    return C_b_n_to_euler(q.toRotationMatrix());
  };
}

// Circles of 30 s, left then right, at 10 Hz, rolling and pitching a few degrees.
Attitude circles(double phase) {
  return [phase](int k) {
    const double t = k / 10.0;
    const double heading = wrap_pi(phase + 2.0 * M_PI * (t < 120.0 ? -t : t - 240.0) / 30.0);
    return Eigen::Vector3d(3.0 * kDegToRad * std::sin(2 * M_PI * t / 7.0 + phase),
                           2.0 * kDegToRad * std::sin(2 * M_PI * t / 11.0 + 2 * phase), heading);
  };
}

void write_true_mag(const std::string& path) {
  const MagLevels mag;
  std::ofstream out(path);
  out << std::setprecision(17) << "# the simulated magnetometer's distortion (navd.toml [mag] keys)\n"
      << "[mag]\nhard_iron_nT = [" << mag.hard_iron_nT.x() << ", " << mag.hard_iron_nT.y() << ", "
      << mag.hard_iron_nT.z() << "]\nsoft_iron = [";
  for (int r = 0; r < 3; ++r)
    out << (r ? ", " : "") << "[" << mag.soft_iron(r, 0) << ", " << mag.soft_iron(r, 1) << ", "
        << mag.soft_iron(r, 2) << "]";
  out << "]\n";
}

}  // namespace

drv::ImuCalibration true_imu_calibration() {
  drv::ImuCalibration c;
  c.serial = 4242;
  c.device_model = "simulated ADC-16 IMU card";
  c.date = "2026-12-01";
  c.has_paper = true;
  // C0 .. C11: 4 m/s^2 per volt, a few percent of ADC cross-coupling (C5, C7).
  c.accel[0] = fit({0.05, 4.0, 0.010, 0.004, 0.0010, 0.020, 0.0020, -0.015, 0.0015, 0.003, -0.002, 0.001});
  c.accel[1] =
      fit({-0.03, 3.95, -0.008, 0.003, -0.0008, 0.012, -0.0015, 0.018, 0.0010, -0.002, 0.0025, -0.001});
  c.accel[2] =
      fit({0.08, 4.05, 0.012, -0.002, 0.0012, -0.010, 0.0010, 0.014, -0.0012, 0.0015, -0.001, 0.002});
  // C0 C1 C2 C3 C5 C7 C9 C10 C11: 2 rad/s per volt (about 300 deg/s at 2.6 V).
  c.gyro[0] = fit({0.002, 2.0, 0.001, 0.0005, 0.004, -0.003, 0, 0, 0});
  c.gyro[1] = fit({-0.001, 2.02, -0.0008, 0.0004, 0.003, 0.0035, 0, 0, 0});
  c.gyro[2] = fit({0.0015, 1.98, 0.0006, -0.0003, -0.0025, 0.002, 0, 0, 0});
  c.accel_thermal.order = 3;
  c.accel_thermal.c << 1e-3, 1e-5, 1e-7, 2e-3, -1e-5, 1e-7, -1.5e-3, 2e-5, -1e-7;
  c.gyro_thermal.order = 1;
  c.gyro_thermal.c.col(0) << 2e-5, -1.5e-5, 1e-5;
  return c;
}

Geodetic calibration_site() { return {52.0 * kDegToRad, 4.37 * kDegToRad, 45.0}; }
double calibration_decimal_year() { return 2026.95; }

std::vector<std::string> calibration_scenario_names() {
  return {"cal-tilt", "cal-turn", "cal-thermal", "cal-mag", "cal-mag-car"};
}

bool is_calibration_scenario(const std::string& name) {
  for (const auto& n : calibration_scenario_names())
    if (n == name) return true;
  return false;
}

std::string simulate_calibration(const std::string& name, std::uint64_t seed, const std::string& dir,
                                 const drv::ImuCalibration* card) {
  if (!is_calibration_scenario(name)) throw std::invalid_argument("unknown calibration scenario " + name);
  std::filesystem::create_directories(dir);
  const drv::ImuCalibration cal = card ? *card : true_imu_calibration();
  const std::string d = dir + "/";
  std::ostringstream s;
  if (name == "cal-tilt") {
    write_tilt(d + "tilt.csv", cal, 50, 1000, 0.0, seed, false);
    write_tilt(d + "tilt_check.csv", cal, 20, 100, 1.0, seed + 1000, true);
    s << "Tilt table: 50 positions x 1000 samples (tilt.csv), 20 check positions (tilt_check.csv).";
  } else if (name == "cal-turn") {
    std::vector<double> rates{0};
    for (const double r : {1.0, 5.0, 20.0, 50.0, 100.0, 150.0, 200.0, 250.0, 300.0}) {
      rates.push_back(r);
      rates.push_back(-r);
    }
    write_turn(d + "turn.csv", cal, rates, 200, seed, false);
    write_turn(d + "turn_check.csv", cal, {-275.0, -120.0, -10.0, 2.5, 30.0, 175.0, 280.0}, 50, seed + 1000,
               true);
    s << "Turn table: 3 axes x 19 rates x 200 samples (turn.csv), check rates (turn_check.csv).";
  } else if (name == "cal-thermal") {
    write_thermal(d + "thermal.csv", cal, seed);
    s << "Thermal chamber: 3 cycles -40..+40 C, level, 1 Hz (thermal.csv; --roll-deg 0 --pitch-deg 0).";
  } else if (name == "cal-mag") {
    write_mag(d + "mag.csv", 5000, 10.0, random_attitudes(seed), seed, false);
    write_mag(d + "mag_check.csv", 2000, 10.0, random_attitudes(seed + 1000), seed + 1000, true);
    s << "Magnetometer: 5000 random 3-D attitudes (mag.csv), 2000 others (mag_check.csv).";
  } else {
    write_mag(d + "mag.csv", 2400, 10.0, circles(0.5), seed, false);
    write_mag(d + "mag_check.csv", 2400, 10.0, circles(2.0), seed + 1000, true);
    s << "Car: 4 circles left and 4 right, roll 3 deg, pitch 2 deg (mag.csv), another drive (mag_check.csv).";
  }
  if (name == "cal-mag" || name == "cal-mag-car")
    write_true_mag(d + "true_calibration.toml");
  else
    drv::write_calibration_file(cal, d + "true_calibration.toml");
  s << " Site 52 N 4.37 E 45 m, " << calibration_decimal_year() << ". True coefficients: " << d
    << "true_calibration.toml.";
  return s.str();
}

}  // namespace navd::sim

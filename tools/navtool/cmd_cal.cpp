// navtool cal: the off-line calibration procedures of Lorga et al. sec. 3
// (docs/calibration.md): accel (tilt table, equation 2), gyro (turn table,
// equation 3), thermal (chamber cycles), mag (the two-step method), apply
// (a calibration on held-back data) and merge (the magnetometer result into
// a navd.toml).
#include <GeographicLib/Utility.hpp>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>

#include "config/config_loader.h"
#include "core/units.h"
#include "drivers/imu/calibration_file.h"
#include "filter/fuse_mag.h"
#include "filter/rotation.h"
#include "runtime/magnetic_setup.h"
#include "tools/cal/apply.h"
#include "tools/cal/cal_csv.h"
#include "tools/cal/mag_cal_file.h"
#include "tools/cal/mag_fit.h"
#include "tools/cal/plots.h"
#include "tools/cal/tables.h"
#include "tools/cal/thermal_fit.h"
#include "tools/navtool/commands.h"

namespace navd::tool {
namespace {

// The site. Each coordinate is required where the procedure uses it: a
// silent default height of 0 would move normal gravity by 3e-4 m/s^2 per
// 100 m, the size of a tilt table's residuals. The unused ones are accepted so
// that one site line serves every procedure.
struct SiteArgs {
  double lat_deg = NAN, lon_deg = NAN, h_m = NAN;
  bool need_lon = false, need_h = false;
  Geodetic site() const {
    const auto require = [](double v, const char* flag, const char* what) {
      if (!std::isfinite(v)) throw CLI::ValidationError(flag, std::string("the site's ") + what + " is required");
    };
    require(lat_deg, "--lat-deg", "latitude");
    if (need_lon) require(lon_deg, "--lon-deg", "longitude");
    if (need_h) require(h_m, "--h-m", "height above the ellipsoid");
    return {lat_deg * kDegToRad, std::isfinite(lon_deg) ? lon_deg * kDegToRad : 0.0, std::isfinite(h_m) ? h_m : 0.0};
  }
};

void add_site(CLI::App* sub, SiteArgs& s, bool need_lon, bool need_h) {
  s.need_lon = need_lon, s.need_h = need_h;
  const auto use = [](bool needed) { return needed ? " (required)" : " (not used here)"; };
  sub->add_option("--lat-deg", s.lat_deg, "latitude of the site (deg; required)")->check(CLI::Range(-90.0, 90.0));
  sub->add_option("--lon-deg", s.lon_deg, std::string("longitude of the site (deg)") + use(need_lon))
      ->check(CLI::Range(-180.0, 360.0));
  sub->add_option("--h-m", s.h_m, std::string("height of the site above the ellipsoid (m)") + use(need_h));
}

struct ImuArgs {
  std::string in, out, base, date, plot;
  std::uint32_t serial = 0;
  SiteArgs site;
};

// The file to add to: --base when given, else a new one.
drv::ImuCalibration start_from(const ImuArgs& a) {
  drv::ImuCalibration cal;
  if (!a.base.empty())
    cal = drv::read_calibration(a.base);
  else
    cal.serial = a.serial, cal.date = a.date;
  return cal;
}

void add_imu_options(CLI::App* sub, ImuArgs& a, const char* in_help) {
  sub->add_option("--in", a.in, in_help)->required();
  sub->add_option("--out", a.out, "calibration file to write (docs/calibration.md)")->required();
  sub->add_option("--base", a.base, "calibration file whose other parts are kept (e.g. the same --out)");
  sub->add_option("--serial", a.serial, "the device's serial number, for a new file")->capture_default_str();
  sub->add_option("--date", a.date, "calibration date, for a new file");
  sub->add_option("--plot", a.plot, "directory for PNG plots of the residuals (gnuplot)");
}

int finish(const drv::ImuCalibration& cal, const std::string& out) {
  drv::write_calibration_file(cal, out);
  std::cout << "wrote " << out << "\n";
  return 0;
}

int cal_accel(const ImuArgs& a) {
  const cal::InertialResult r = cal::calibrate_tilt_table(a.in, a.site.site());
  std::cout << cal::describe(r);
  if (!a.plot.empty()) std::cout << "plot: " << cal::plot_inertial(r, a.plot) << "\n";
  drv::ImuCalibration c = start_from(a);
  cal::store(r, c);
  return finish(c, a.out);
}

int cal_gyro(const ImuArgs& a) {
  const cal::InertialResult r = cal::calibrate_turn_table(a.in, a.site.site().lat_rad);
  std::cout << cal::describe(r);
  if (!a.plot.empty()) std::cout << "plot: " << cal::plot_inertial(r, a.plot) << "\n";
  drv::ImuCalibration c = start_from(a);
  cal::store(r, c);
  return finish(c, a.out);
}

struct ThermalArgs {
  ImuArgs imu;
  std::string cal;
  double roll_deg = 0.0, pitch_deg = 0.0;
  cal::ThermalOptions opt;
  bool manufacturer = false;
};

int cal_thermal(const ThermalArgs& a) {
  cal::ThermalOptions o = a.opt;
  o.site = a.imu.site.site();
  o.roll_rad = a.roll_deg * kDegToRad;
  o.pitch_rad = a.pitch_deg * kDegToRad;
  o.manufacturer = a.manufacturer;
  drv::ImuCalibration c = drv::read_calibration(a.cal);
  const cal::ThermalResult r = cal::fit_thermal(a.imu.in, c, o);
  std::cout << cal::describe(r);
  if (!a.imu.plot.empty()) std::cout << "plot: " << cal::plot_thermal(r, a.imu.plot) << "\n";
  cal::store(r, c);
  return finish(c, a.imu.out);
}

struct MagArgs {
  std::string in, out, date, model = "wmm2025", model_dir, plot;
  double field_nT = NAN;
  SiteArgs site;
};

// RMS heading error (deg) of the levelled compass against the file's heading.
double heading_rms_deg(const cal::CalCsv& in, const std::vector<Eigen::Vector3d>& B_b,
                       const Eigen::Vector3d& B_ref_n) {
  const std::vector<double> roll = in.numbers("roll_deg"), pitch = in.numbers("pitch_deg"),
                            heading = in.numbers("heading_deg");
  double sum = 0.0;
  for (std::size_t k = 0; k < B_b.size(); ++k) {
    const double h = magnetic_heading_rad(B_b[k], roll[k] * kDegToRad, pitch[k] * kDegToRad, B_ref_n);
    sum += std::pow(wrap_pi(h - heading[k] * kDegToRad) * kRadToDeg, 2);
  }
  return std::sqrt(sum / static_cast<double>(B_b.size()));
}

int cal_mag(const MagArgs& a) {
  const bool given = std::isfinite(a.field_nT);
  const bool site = std::isfinite(a.site.lat_deg);
  if (given == site)
    throw CLI::ValidationError("--field-nT or --lat-deg/--lon-deg/--h-m/--date",
                               "give the reference field magnitude or the site and date (one of the two)");
  Eigen::Vector3d B_ref_n = Eigen::Vector3d::Constant(NAN);
  double F = a.field_nT;
  if (site) {
    if (a.date.empty())
      throw CLI::ValidationError("--date", "the date of the magnetic model is required with the site");
    const double year = GeographicLib::Utility::fractionalyear<double>(a.date);
    const MagneticReference ref = runtime::load_magnetic_model(a.model, a.model_dir);
    B_ref_n = ref.field_n_nT(a.site.site(), year);
    F = B_ref_n.norm();
    std::cout << "reference field (" << a.model << ", " << a.date << "): " << F << " nT, horizontal "
              << B_ref_n.head<2>().norm() << " nT\n";
  }
  const cal::CalCsv in(a.in, {"mag_x_nT", "mag_y_nT", "mag_z_nT"});
  const std::vector<double> x = in.numbers("mag_x_nT"), y = in.numbers("mag_y_nT"),
                            z = in.numbers("mag_z_nT");
  std::vector<Eigen::Vector3d> m(x.size());
  for (std::size_t k = 0; k < m.size(); ++k) m[k] = {x[k], y[k], z[k]};
  const cal::MagFit f = cal::fit_magnetometer(m, F);
  std::cout << cal::describe(f);
  if (!a.plot.empty()) std::cout << "plot: " << cal::plot_mag(m, f, a.plot) << "\n";
  if (in.has("roll_deg") && in.has("pitch_deg") && in.has("heading_deg")) {
    if (B_ref_n.allFinite()) {
      std::vector<Eigen::Vector3d> after(m.size());
      for (std::size_t k = 0; k < m.size(); ++k) after[k] = f.apply(m[k]);
      std::cout << "heading error RMS (levelled compass against heading_deg, magnetometer axes = body "
                   "axes): "
                << heading_rms_deg(in, m, B_ref_n) << " deg before, " << heading_rms_deg(in, after, B_ref_n)
                << " deg after\n";
    } else {
      std::cout << "heading reference present: give the site and date instead of --field-nT to compare\n";
    }
  }
  cal::write_mag_calibration(f, a.out);
  std::cout << "wrote " << a.out << " (navtool run --mag-cal " << a.out << ")\n";
  return 0;
}

struct ApplyArgs {
  std::vector<std::string> cal;
  std::string in, out;
  bool manufacturer = false;
};

int cal_apply(const ApplyArgs& a) {
  cal::Calibrations c = cal::load_calibrations(a.cal);
  c.manufacturer = a.manufacturer;
  std::cout << cal::apply_calibrations(c, a.in, a.out) << " written to " << a.out << "\n";
  return 0;
}

struct MergeArgs {
  std::string config, mag_cal, out;
};

int cal_merge(const MergeArgs& a) {
  NavdConfig cfg = load_config(a.config);
  const cal::MagCalibration m = cal::read_mag_calibration(a.mag_cal);
  cfg.filter.mag.hard_iron_nT = m.hard_iron_nT;
  cfg.filter.mag.soft_iron = m.soft_iron;
  const std::string text = to_toml(cfg);
  parse_config(text, a.out);  // what is written must load
  std::ofstream out(a.out, std::ios::binary | std::ios::trunc);
  if (!(out << text) || !out.flush()) throw std::runtime_error(a.out + ": cannot write");
  std::cout << "wrote " << a.out << ": " << a.config << " with [mag] hard_iron_nT and soft_iron from "
            << a.mag_cal << "\n";
  return 0;
}

std::map<const CLI::App*, std::function<int()>>& leaf_actions() {
  static std::map<const CLI::App*, std::function<int()>> a;
  return a;
}

NAVTOOL_COMMAND([](CLI::App& app) {
  auto* cal =
      app.add_subcommand("cal", "Off-line calibration: tilt table, turn table, thermal, magnetometer");
  cal->require_subcommand(1);

  auto* accel = cal->add_subcommand("accel", "Tilt table: equation 2 for the accelerometers");
  auto ia = std::make_shared<ImuArgs>();
  add_imu_options(accel, *ia, "tilt.csv: roll_deg,pitch_deg,v_ax_V,v_ay_V,v_az_V");
  add_site(accel, ia->site, false, true);
  leaf_actions()[accel] = [ia] { return cal_accel(*ia); };

  auto* gyro = cal->add_subcommand("gyro", "Turn table: equation 3 for the gyros");
  auto ig = std::make_shared<ImuArgs>();
  add_imu_options(gyro, *ig, "turn.csv: axis,rate_dps,v_gx_V,v_gy_V,v_gz_V");
  add_site(gyro, ig->site, false, false);
  leaf_actions()[gyro] = [ig] { return cal_gyro(*ig); };

  auto* thermal = cal->add_subcommand("thermal", "Thermal chamber: output against temperature, hysteresis");
  auto it = std::make_shared<ThermalArgs>();
  thermal->add_option("--in", it->imu.in, "thermal.csv: t_s,temp_C,v_ax_V,..,v_gz_V")->required();
  thermal->add_option("--cal", it->cal, "calibration file with the polynomials (cal accel, cal gyro)")
      ->required();
  thermal->add_option("--out", it->imu.out, "calibration file to write: --cal with [thermal]")->required();
  thermal->add_option("--roll-deg", it->roll_deg, "roll of the IMU in the chamber")->capture_default_str();
  thermal->add_option("--pitch-deg", it->pitch_deg, "pitch of the IMU in the chamber")->capture_default_str();
  thermal->add_option("--accel-order", it->opt.accel_order, "polynomial order, accelerometers")
      ->check(CLI::Range(1, ThermalModel::kMaxOrder))
      ->capture_default_str();
  thermal->add_option("--gyro-order", it->opt.gyro_order, "polynomial order, gyros")
      ->check(CLI::Range(1, ThermalModel::kMaxOrder))
      ->capture_default_str();
  thermal->add_option("--ref-C", it->opt.reference_C, "reference temperature T_ref")->capture_default_str();
  thermal->add_option("--plot", it->imu.plot, "directory for PNG plots of the error against temperature (gnuplot)");
  thermal->add_flag("--manufacturer", it->manufacturer, "convert with the scale-and-bias model");
  add_site(thermal, it->imu.site, false, true);
  leaf_actions()[thermal] = [it] { return cal_thermal(*it); };

  auto* mag = cal->add_subcommand("mag", "Magnetometer: the two-step method (no attitude reference)");
  auto im = std::make_shared<MagArgs>();
  mag->add_option("--in", im->in, "mag.csv: t_s,mag_x_nT,mag_y_nT,mag_z_nT (raw)")->required();
  mag->add_option("--out", im->out, "magnetometer calibration file to write")->required();
  mag->add_option("--field-nT", im->field_nT, "reference field magnitude (nT)")->check(CLI::PositiveNumber);
  add_site(mag, im->site, true, true);
  mag->add_option("--date", im->date, "date of the reference field: YYYY-MM-DD or a decimal year");
  mag->add_option("--model", im->model, "magnetic model (docs/magnetic.md)")->capture_default_str();
  mag->add_option("--model-dir", im->model_dir, "directory of the magnetic model");
  mag->add_option("--plot", im->plot, "directory for a PNG plot of the field before and after (gnuplot)");
  leaf_actions()[mag] = [im] { return cal_mag(*im); };

  auto* apply = cal->add_subcommand("apply", "Apply calibration files to raw columns (held-back check)");
  auto ip = std::make_shared<ApplyArgs>();
  apply->add_option("--cal", ip->cal, "calibration file(s): IMU and/or magnetometer")->required();
  apply->add_option("--in", ip->in, "raw CSV: tilt, turn, thermal or mag format")->required();
  apply->add_option("--out", ip->out, "calibrated CSV to write")->required();
  apply->add_flag("--manufacturer", ip->manufacturer, "use the scale-and-bias model");
  leaf_actions()[apply] = [ip] { return cal_apply(*ip); };

  auto* merge =
      cal->add_subcommand("merge", "Write a navd.toml with the magnetometer calibration's [mag] keys");
  auto mm = std::make_shared<MergeArgs>();
  merge->add_option("--config", mm->config, "navd.toml to start from")->required();
  merge->add_option("--mag-cal", mm->mag_cal, "file of navtool cal mag")->required();
  merge->add_option("--out", mm->out, "navd.toml to write")->required();
  leaf_actions()[merge] = [mm] { return cal_merge(*mm); };

  set_action(cal, [cal] {
    for (const CLI::App* sub : cal->get_subcommands()) {
      try {
        return leaf_actions().at(sub)();
      } catch (const std::exception& e) {
        std::cerr << "navtool cal " << sub->get_name() << ": " << e.what() << "\n";
        return 1;
      }
    }
    return 2;
  });
});

}  // namespace
}  // namespace navd::tool

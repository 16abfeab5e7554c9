#include "tests/cal/cal_fixtures.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "core/units.h"
#include "filter/fuse_mag.h"
#include "filter/rotation.h"
#include "runtime/magnetic_setup.h"
#include "tools/sim/cal_sim.h"

namespace navd::test {
namespace {
std::string root() {
  static const std::string r = [] {
    const std::string d =
        std::filesystem::temp_directory_path().string() + "/navd_cal_" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    std::atexit([] { std::filesystem::remove_all(root()); });
    return d;
  }();
  return r;
}
}  // namespace

const std::string& scenario_dir(const std::string& name) {
  static std::map<std::string, std::string> dirs;
  auto it = dirs.find(name);
  if (it == dirs.end()) {
    const std::string d = root() + "/" + name;
    sim::simulate_calibration(name, 1, d);
    it = dirs.emplace(name, d).first;
  }
  return it->second;
}

std::string out_dir(const std::string& test) {
  const std::string d = root() + "/out_" + test;
  std::filesystem::create_directories(d);
  return d;
}

std::vector<Eigen::Vector3d> columns3(const cal::CalCsv& in, const std::string& x, const std::string& y,
                                      const std::string& z) {
  const std::vector<double> a = in.numbers(x), b = in.numbers(y), c = in.numbers(z);
  std::vector<Eigen::Vector3d> v(a.size());
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = {a[k], b[k], c[k]};
  return v;
}

HeadingError compass_error(const cal::CalCsv& in, const std::vector<Eigen::Vector3d>& B) {
  const Eigen::Vector3d ref = runtime::load_magnetic_model("wmm2025").field_n_nT(
      sim::calibration_site(), sim::calibration_decimal_year());
  const std::vector<double> r = in.numbers("roll_deg"), p = in.numbers("pitch_deg"),
                            h = in.numbers("heading_deg");
  HeadingError e;
  double s = 0.0;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const double err =
        wrap_pi(magnetic_heading_rad(B[k], r[k] * kDegToRad, p[k] * kDegToRad, ref) - h[k] * kDegToRad) *
        kRadToDeg;
    s += err * err;
    e.max_deg = std::max(e.max_deg, std::abs(err));
  }
  e.rms_deg = std::sqrt(s / static_cast<double>(B.size()));
  return e;
}

double rms_error(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]).squaredNorm();
  return std::sqrt(s / (3.0 * static_cast<double>(a.size())));
}

}  // namespace navd::test

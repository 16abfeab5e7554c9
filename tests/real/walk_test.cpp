// The real recording walk_0827 end to end (docs/real_data.md): the UBX
// capture through navd's own decoder, the IMU log through the generic
// importer with its RTKLIB time tags, the config a user writes from the
// recording's static start, and navd's solution against the receiver's RTK
// solution (.pos), with every fix and with GNSS removed for 10 s windows.
// The thresholds are those of docs/real_data.md, "Figures": what navd
// reaches on this walk today with a margin of about 1.5 (it does not yet meet
// the targets for a car), so that a regression shows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "config/config_loader.h"
#include "filter/earth.h"
#include "io/generic_imu.h"
#include "io/rtklib_pos.h"
#include "runtime/gps_capture.h"
#include "runtime/run_inputs.h"

namespace navd {
namespace {

const std::string kDir = NAVD_REAL_DATA_DIR "/walk_0827";
const char* kImuMap = "columns=ax,ay,az,gx,gy,gz,tick; accel=g; gyro=deg/s; axes=x,-y,-z; tag=imu_1730.csv.tag";

struct Fix {
  std::int64_t t_ns;
  Eigen::Vector3d r_e_m;
  Eigen::Vector3d sigma_n_m;
  double gps_time_offset_s;  // the filter's: a fix stamped t is valid at IMU time t + this
};

struct Walk {
  NavdConfig cfg;
  runtime::RunInputs in;
  std::vector<GpsSample> ref;  // the RTK .pos solution
};

const Walk& walk() {
  static const Walk loaded = [] {
    Walk w;
    w.cfg = load_config(NAVD_SOURCE_DIR "/tests/real/walk_0827.toml");
    w.in.imu = io::read_generic_imu(kDir + "/imu_1730.csv", io::parse_generic_imu_map(kImuMap)).samples.data;
    w.in.gps = runtime::read_gps_capture(kDir + "/gnss_1730.ubx", w.cfg.devices.gps).samples;
    w.ref = io::read_rtklib_pos(kDir + "/gnss_1730_sf.pos").data;
    return w;
  }();
  return loaded;
}

struct WalkRun {
  runtime::FeedResult result;
  std::vector<Fix> solutions;
};

WalkRun run_walk(const Walk& w, const std::vector<std::pair<double, double>>& outages_s) {
  runtime::RunInputs in = w.in;
  in.gps.clear();
  const std::int64_t t0 = w.in.imu.front().t_ns;
  for (const GpsSample& g : w.in.gps) {
    const double t = ns_to_s(g.t_ns - t0);
    bool out = false;
    for (const auto& [a, b] : outages_s) out |= t >= a && t < b;
    if (!out) in.gps.push_back(g);
  }
  WalkRun r;
  runtime::FeedSinks sinks;
  sinks.solution = [&](const Solution& s) {
    r.solutions.push_back({s.t_ns, s.r_e_m, s.sigma_r_n_m, s.estimate.gps_time_offset_s});
  };
  r.result = runtime::run_inputs(w.cfg, nullptr, in, runtime::RunOptions{}, sinks);
  return r;
}

// Horizontal error (m) of the solution at the reference epoch, interpolated
// between the two solutions around it, and the solution's horizontal sigma;
// false outside the solution's span.
bool horizontal_error(const WalkRun& r, const GpsSample& ref, double& err, double& sigma) {
  const auto at = [&r](std::int64_t t_ns) {
    return std::lower_bound(r.solutions.begin(), r.solutions.end(), t_ns,
                            [](const Fix& f, std::int64_t t) { return f.t_ns < t; });
  };
  auto it = at(ref.t_ns);
  if (it == r.solutions.begin() || it == r.solutions.end()) return false;
  // The fix is valid at IMU time t + the offset the filter has for it.
  const std::int64_t t_ns = ref.t_ns + s_to_ns(it->gps_time_offset_s);
  it = at(t_ns);
  if (it == r.solutions.begin() || it == r.solutions.end()) return false;
  const Fix& a = *(it - 1);
  const Fix& b = *it;
  const double u = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  const Eigen::Vector3d r_e = a.r_e_m + u * (b.r_e_m - a.r_e_m);
  // The .pos height is the receiver's MSL height (docs/real_data.md): compare
  // horizontally only.
  const Eigen::Vector3d d_n = earth::C_n_e(ref.lat_rad, ref.lon_rad).transpose() *
                              (r_e - earth::geodetic_to_ecef({ref.lat_rad, ref.lon_rad, ref.h_m}));
  err = d_n.head<2>().norm();
  sigma = a.sigma_n_m.head<2>().norm();
  return true;
}

TEST(RealWalk, InputsDecodeAndShareTheGpsTimeBase) {
  const Walk& w = walk();
  EXPECT_GT(w.in.imu.size(), 20000u);
  EXPECT_EQ(w.in.gps.size(), 536u);
  EXPECT_EQ(w.ref.size(), 536u);
  // The receiver's NAV-PVT and the .pos are the same epochs on one time base.
  EXPECT_LT(std::abs(w.in.gps.front().t_ns - w.ref.front().t_ns), 2'000'000);
  // The IMU log starts 1.2 s after the first fix (its tag file's start).
  EXPECT_NEAR(ns_to_s(w.in.imu.front().t_ns - w.in.gps.front().t_ns), 1.2, 0.1);
}

TEST(RealWalk, TracksTheRtkSolutionWithEveryFix) {
  const Walk& w = walk();
  const WalkRun r = run_walk(w, {});
  const NavCounters& c = r.result.counters;
  double sum2 = 0.0, worst = 0.0;
  int n = 0;
  for (const GpsSample& ref : w.ref) {
    double e, s;
    if (ref.fix != GpsFix::RtkFixed || !horizontal_error(r, ref, e, s)) continue;
    sum2 += e * e;
    worst = std::max(worst, e);
    ++n;
  }
  const double rms = std::sqrt(sum2 / n);
  const std::int64_t rejected = c.rejected[static_cast<int>(MeasType::GpsPos)];
  const std::int64_t fused = c.fused[static_cast<int>(MeasType::GpsPos)];
  std::printf("all fixes: %d RTK-fixed epochs, horizontal RMS %.4f m, max %.4f m; gps_pos %lld fused, %lld "
              "rejected; %lld resets, %lld inflations, sigma scale %.2f, IMU noise scale %.2f\n",
              n, rms, worst, static_cast<long long>(fused), static_cast<long long>(rejected),
              static_cast<long long>(c.gps_resets), static_cast<long long>(c.gps_inflations), c.gps_sigma_scale,
              c.imu_noise_scale);
  EXPECT_GT(n, 250);
  EXPECT_LT(rms, 1.0);
  EXPECT_LT(worst, 5.0);
  EXPECT_LE(rejected, (fused + rejected) * 15 / 100);
  EXPECT_EQ(c.gps_resets, 0) << "a run of rejections inflates the covariance; a reset is the last resort";
}

TEST(RealWalk, BridgesTenSecondGnssOutages) {
  const Walk& w = walk();
  // Five 10 s windows while walking (it walks from 13 s to 115 s).
  const std::vector<std::pair<double, double>> outages = {{20, 30}, {40, 50}, {60, 70}, {80, 90}, {100, 110}};
  const WalkRun r = run_walk(w, outages);
  const std::int64_t t0 = w.in.imu.front().t_ns;
  double sum_max = 0.0, worst_ratio = 0.0;
  for (const auto& [a, b] : outages) {
    double max_e = 0.0, ratio = 0.0;
    int evaluated = 0;
    for (const GpsSample& ref : w.ref) {
      const double t = ns_to_s(ref.t_ns - t0);
      double e, s;
      if (t < a || t >= b || !horizontal_error(r, ref, e, s)) continue;
      ++evaluated;
      if (e > max_e) {
        max_e = e;
        ratio = e / s;
      }
    }
    EXPECT_EQ(evaluated, 40) << "the solution must cover every reference epoch of the window";
    std::printf("outage %.0f-%.0f s: max horizontal error %.2f m, error/sigma there %.2f\n", a, b, max_e, ratio);
    sum_max += max_e;
    worst_ratio = std::max(worst_ratio, ratio);
  }
  const double mean_max = sum_max / outages.size();
  std::printf("10 s outages: mean of maxima %.2f m, worst error/sigma %.2f\n", mean_max, worst_ratio);
  EXPECT_LT(mean_max, 40.0);
  // navd is overconfident on this walk (docs/real_data.md): the bound is
  // today's figure with a margin, not the target of 3.
  EXPECT_LT(worst_ratio, 15.0);
}

}  // namespace
}  // namespace navd

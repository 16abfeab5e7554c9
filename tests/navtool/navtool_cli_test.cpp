// navtool end to end, as a user runs it: the files a simulation writes go
// through `navtool run` and `navtool eval`; bad input gets a clear error that
// names the file, line and field, or a counted skip, and never a crash; the
// KF-GINS dataset formats run through the same filter.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/support/process.h"
#include "tools/sim/scenario.h"
#include "tools/sim/sim_writer.h"

namespace navd::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

using Result = CommandResult;

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

void write_lines(const fs::path& p, const std::vector<std::string>& v) {
  std::ofstream out(p);
  for (const auto& l : v) out << l << "\n";
}

class NavtoolCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("navtool_cli_" + std::to_string(::getpid()));
    sim_ = new sim::Simulation(sim::simulate(sim::load_scenario("van"), 3, 90.0));
    sim::write_simulation(*sim_, dir_.string());
  }
  static void TearDownTestSuite() {
    fs::remove_all(dir_);
    delete sim_;
  }
  static std::string f(const char* name) { return (dir_ / name).string(); }
  static std::string run_args(const std::string& imu, const std::string& config) {
    return "run --config " + config + " --imu " + imu + " --gps " + f("gps.csv") + " --mag " + f("mag.csv") +
           " --out " + f("solution.csv");
  }
  static fs::path dir_;
  static sim::Simulation* sim_;
};
fs::path NavtoolCli::dir_;
sim::Simulation* NavtoolCli::sim_ = nullptr;

TEST_F(NavtoolCli, RunAndEvalASimulatedDrive) {
  const Result run = navtool(run_args(f("imu.csv"), f("navd.toml")));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("imu.csv: 18001 rows, 0 skipped"));
  const Result ev = navtool("eval --truth " + f("truth.csv") + " --solution " + f("solution.csv") + " --from 30 --json");
  ASSERT_EQ(ev.status, 0) << ev.output;
  EXPECT_THAT(ev.output, HasSubstr("\"north_m\""));
}

TEST_F(NavtoolCli, RunDecodesTheRawRecordingWithTheConfigItCarries) {
  // No --config: the one recorded in the navlog's header; the calibration too.
  const Result run = navtool("run --log " + f("raw.navlog") + " --out " + f("solution_log.csv"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("calibration from " + f("raw.navlog") + " (header)"));
  EXPECT_THAT(run.output, Not(HasSubstr("navtool run: " + f("raw.navlog") + ":"))) << "a warning";
  // With the config file, its calibration_file next to it is used.
  const Result cfg = navtool("run --log " + f("raw.navlog") + " --config " + f("navd.toml") +
                             " --out " + f("solution_log.csv"));
  ASSERT_EQ(cfg.status, 0) << cfg.output;
  EXPECT_THAT(cfg.output, HasSubstr("calibration from " + f("calibration.toml")));
  const Result ev = navtool("eval --truth " + f("truth.csv") + " --solution " + f("solution_log.csv") +
                            " --from 30 --json");
  ASSERT_EQ(ev.status, 0) << ev.output;
  EXPECT_THAT(ev.output, HasSubstr("\"north_m\""));
}

TEST_F(NavtoolCli, RunLogRefusesCsvInputsAndNamesAMissingFile) {
  const Result both = navtool("run --log " + f("raw.navlog") + " --imu " + f("imu.csv") + " --out " +
                              f("x.csv"));
  EXPECT_NE(both.status, 0);
  EXPECT_THAT(both.output, HasSubstr("--log"));
  const Result missing = navtool("run --log " + f("nope.navlog") + " --out " + f("x.csv"));
  EXPECT_NE(missing.status, 0);
  EXPECT_THAT(missing.output, HasSubstr("nope.navlog"));
}

// navtool obs reads its inputs as navtool run does: the CSV files (windows
// detected from the motion, the plot written) and the navlog through the
// drivers; an unknown state block is named.
TEST_F(NavtoolCli, ObsReportsTheGramianPerWindowFromCsvAndFromTheNavlog) {
  const fs::path plots = dir_ / "obs_plots";
  fs::create_directories(plots);
  const Result csv = navtool("obs --config " + f("navd.toml") + " --imu " + f("imu.csv") + " --gps " + f("gps.csv") +
                             " --mag " + f("mag.csv") + " --plot " + plots.string());
  ASSERT_EQ(csv.status, 0) << csv.output;
  for (const char* s : {"window static:", "window straight:", "window turning:", "window run:",
                        "info  G = sum Phi^T H^T R^-1 H Phi", "plain G = sum Phi^T H^T H Phi", "heading_rad"})
    EXPECT_THAT(csv.output, HasSubstr(s));
  EXPECT_TRUE(fs::exists(plots / "obs_singular_values.png"));
  const Result log = navtool("obs --log " + f("raw.navlog") + " --from 20 --to 60");
  ASSERT_EQ(log.status, 0) << log.output;
  EXPECT_THAT(log.output, HasSubstr("window from-to: 20.00 to 60.00 s"));
  const Result bad = navtool("obs --log " + f("raw.navlog") + " --states accel_scal");
  EXPECT_NE(bad.status, 0);
  EXPECT_THAT(bad.output, HasSubstr("unknown state block 'accel_scal'"));
}

TEST_F(NavtoolCli, BadImuRowsAreSkippedCountedAndNamed) {
  std::vector<std::string> l = lines_of(f("imu.csv"));
  ASSERT_GT(l.size(), 5000u);
  // Line numbers are 1-based: line 1 is the comment, 2 the header.
  const auto field = [](std::string& line, int k, const std::string& v) {
    std::size_t b = 0;
    for (int i = 0; i < k; ++i) b = line.find(',', b) + 1;
    line.replace(b, line.find(',', b) - b, v);
  };
  field(l[2999], 0, "abc");  // line 3000: not a number
  field(l[3999], 2, "nan");  // line 4000: NaN
  l[4999] = l[4990];         // line 5000: time goes backwards
  write_lines(dir_ / "bad_imu.csv", l);
  const Result r = navtool(run_args(f("bad_imu.csv"), f("navd.toml")));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("3 skipped"));
  EXPECT_THAT(r.output, HasSubstr("bad_imu.csv:3000: field t_s"));
  EXPECT_THAT(r.output, HasSubstr("bad_imu.csv:4000: field gyro_y_radps"));
  EXPECT_THAT(r.output, HasSubstr("bad_imu.csv:5000: field t_s"));
}

TEST_F(NavtoolCli, MissingColumnIsAnErrorNamingIt) {
  std::vector<std::string> l = lines_of(f("imu.csv"));
  l[1].replace(l[1].find("accel_y_mps2"), 12, "accel_q_mps2");
  write_lines(dir_ / "nocol_imu.csv", l);
  const Result r = navtool(run_args(f("nocol_imu.csv"), f("navd.toml")));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("nocol_imu.csv:2"));
  EXPECT_THAT(r.output, HasSubstr("accel_y_mps2"));
}

TEST_F(NavtoolCli, MistypedConfigKeyIsAnErrorWithFileLineAndSuggestion) {
  std::vector<std::string> l = lines_of(f("navd.toml"));
  std::size_t line = 0;
  for (std::size_t i = 0; i < l.size(); ++i)
    if (l[i].rfind("gyro_arw_deg_per_sqrt_h", 0) == 0) {
      l[i].replace(0, 23, "gyro_arw_deg_per_sqrth");
      line = i + 1;
    }
  ASSERT_GT(line, 0u);
  write_lines(dir_ / "typo.toml", l);
  const Result r = navtool(run_args(f("imu.csv"), f("typo.toml")));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_THAT(r.output, HasSubstr("typo.toml:" + std::to_string(line) + ": imu.gyro_arw_deg_per_sqrth"));
  EXPECT_THAT(r.output, HasSubstr("gyro_arw_deg_per_sqrt_h"));
}

// The KF-GINS text formats: IMU increments and GNSS positions without
// velocity, written from the simulation, run through the same filter.
TEST_F(NavtoolCli, KfGinsFormatsRunThroughTheFilter) {
  {
    std::ofstream imu(dir_ / "kf_imu.txt");
    imu.precision(17);
    for (std::size_t i = 1; i < sim_->imu.size(); ++i) {
      const ImuSample& a = sim_->imu[i - 1];
      const ImuSample& b = sim_->imu[i];
      const double dt = ns_to_s(b.t_ns - a.t_ns);
      const Eigen::Vector3d dth = 0.5 * (a.w_ib_b_radps + b.w_ib_b_radps) * dt;
      const Eigen::Vector3d dv = 0.5 * (a.f_b_mps2 + b.f_b_mps2) * dt;
      imu << ns_to_s(b.t_ns) << ' ' << dth.x() << ' ' << dth.y() << ' ' << dth.z() << ' ' << dv.x() << ' ' << dv.y()
          << ' ' << dv.z() << '\n';
    }
    std::ofstream gnss(dir_ / "kf_gnss.txt");
    gnss.precision(12);
    for (const GpsSample& g : sim_->gps)
      gnss << ns_to_s(g.t_ns) << ' ' << g.lat_rad * 180.0 / M_PI << ' ' << g.lon_rad * 180.0 / M_PI << ' ' << g.h_m
           << ' ' << g.sigma_r_n_m.x() << ' ' << g.sigma_r_n_m.y() << ' ' << g.sigma_r_n_m.z() << '\n';
  }
  std::vector<std::string> cfg = lines_of(f("navd.toml"));
  for (auto& l : cfg) {
    if (l.rfind("mode = \"vector\"", 0) == 0) l = "mode = \"off\"";
  }
  write_lines(dir_ / "kf.toml", cfg);
  const Result r = navtool("run --format kf-gins --config " + f("kf.toml") + " --imu " + f("kf_imu.txt") + " --gps " +
                           f("kf_gnss.txt") + " --out " + f("kf_solution.csv"));
  ASSERT_EQ(r.status, 0) << r.output;
  const Result ev =
      navtool("eval --truth " + f("truth.csv") + " --solution " + f("kf_solution.csv") + " --from 80 --json");
  ASSERT_EQ(ev.status, 0) << ev.output;
  // Without GPS velocity and magnetometer, aligned in motion: centimetres.
  const auto rms = [&](const std::string& name) {
    const std::size_t p = ev.output.find("\"" + name + "\"");
    const std::size_t q = ev.output.find("\"rms\":", p);
    return std::stod(ev.output.substr(q + 6));
  };
  EXPECT_LT(rms("north_m"), 0.05) << ev.output;
  EXPECT_LT(rms("east_m"), 0.05) << ev.output;
}

}  // namespace
}  // namespace navd::test

namespace navd::test {
namespace {

// The generic IMU importer, told imu.csv's own layout, reads it to the same
// samples: the solution is byte for byte the csv path's. An RTKLIB .pos of
// the same fixes runs through the filter too.
TEST_F(NavtoolCli, GenericImuAndRtklibPosImportersRunThroughTheFilter) {
  ASSERT_EQ(navtool(run_args(f("imu.csv"), f("navd.toml"))).status, 0);
  const Result g = navtool("run --config " + f("navd.toml") + " --imu " + f("imu.csv") + " --gps " + f("gps.csv") +
                           " --mag " + f("mag.csv") + " --out " + f("generic_solution.csv") +
                           " --imu-format generic --imu-map 'header=2; columns=t,gx,gy,gz,ax,ay,az,-,-,-'");
  ASSERT_EQ(g.status, 0) << g.output;
  std::vector<std::string> a = lines_of(f("solution.csv")), b = lines_of(f("generic_solution.csv"));
  ASSERT_GT(a.size(), 1000u);
  a.erase(a.begin());  // the comment line names the inputs
  b.erase(b.begin());
  EXPECT_TRUE(a == b) << "the generic importer changed the samples";
  {
    std::ofstream pos(dir_ / "sol.pos");
    pos << "%  GPST  latitude(deg) longitude(deg) height(m) Q ns sdn(m) sde(m) sdu(m) sdne(m) sdeu(m) sdun(m) "
           "age(s) ratio vn(m/s) ve(m/s) vu(m/s) sdvn sdve sdvu sdvne sdveu sdvun\n";
    pos.precision(12);
    for (const GpsSample& s : sim_->gps)
      pos << "0 " << ns_to_s(s.t_ns) << ' ' << s.lat_rad * 180.0 / M_PI << ' ' << s.lon_rad * 180.0 / M_PI << ' '
          << s.h_m << " 1 20 " << s.sigma_r_n_m.x() << ' ' << s.sigma_r_n_m.y() << ' ' << s.sigma_r_n_m.z()
          << " 0 0 0 0 0 " << s.v_n_mps.x() << ' ' << s.v_n_mps.y() << ' ' << -s.v_n_mps.z() << ' ' << s.sigma_v_mps
          << ' ' << s.sigma_v_mps << ' ' << s.sigma_v_mps << " 0 0 0\n";
  }
  const Result p = navtool("run --config " + f("navd.toml") + " --imu " + f("imu.csv") + " --gps " + f("sol.pos") +
                           " --gps-format rtklib-pos --mag " + f("mag.csv") + " --out " + f("pos_solution.csv"));
  ASSERT_EQ(p.status, 0) << p.output;
  EXPECT_THAT(p.output, HasSubstr("0 resets"));
  const Result ev = navtool("eval --truth " + f("truth.csv") + " --solution " + f("pos_solution.csv") + " --from 30");
  ASSERT_EQ(ev.status, 0) << ev.output;
  const Result bad = navtool(run_args(f("imu.csv"), f("navd.toml")) + " --imu-map 'columns=t'");
  EXPECT_NE(bad.status, 0);
  EXPECT_THAT(bad.output, HasSubstr("--imu-map"));
}

}  // namespace
}  // namespace navd::test

// navtool eval end to end: files in, JSON out, a PNG written.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tests/support/temp_file.h"

namespace {

std::string run(const std::string& cmd, int& status) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  status = pclose(p);
  return out;
}

TEST(CmdEval, JsonAndPlot) {
  const std::string header = "t_s,lat_deg,lon_deg,h_m,vn_mps,ve_mps,vd_mps,roll_deg,pitch_deg,yaw_deg";
  std::ofstream truth(navd::test::temp_path("truth.csv")), sol(navd::test::temp_path("solution.csv"));
  truth << "# truth\n" << header << "\n";
  sol << header << ",sigma_n_m,sigma_e_m,sigma_d_m,sigma_vn_mps,sigma_ve_mps,sigma_vd_mps,"
                   "sigma_roll_deg,sigma_pitch_deg,sigma_yaw_deg,status\n";
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.1 * k;
    truth << t << ",45,7,100,0,0,0,0,0,179.9\n";
    sol << t << ",45,7,100.5,0,0,0,0,0,-179.9,1,1,1,0.1,0.1,0.1,1,1,1,1\n";
  }
  truth.close();
  sol.close();
  const std::string png = navd::test::temp_path("errors.png");
  std::filesystem::remove(png);
  int status = 0;
  const std::string out =
      run(std::string(NAVD_BINARY_DIR) + "/tools/navtool eval --truth " +
              navd::test::temp_path("truth.csv") + " --solution " +
              navd::test::temp_path("solution.csv") + " --from 2 --json --plot " + png + " 2>&1",
          status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find("\"epochs\": 81"), std::string::npos) << out;
  EXPECT_NE(out.find("\"down_m\": {\"rms\": 0.5"), std::string::npos) << out;
  EXPECT_NE(out.find("\"heading_deg\": {\"rms\": 0.2"), std::string::npos) << out;
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
}

TEST(CmdEval, MissingColumnIsAClearError) {
  std::ofstream(navd::test::temp_path("truth.csv")) << "t_s,lat_deg\n0,45\n";
  int status = 0;
  const std::string out = run(std::string(NAVD_BINARY_DIR) + "/tools/navtool eval --truth " +
                                  navd::test::temp_path("truth.csv") + " --solution x.csv 2>&1",
                              status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("truth.csv:1: column lon_deg, h_m"), std::string::npos) << out;
}

}  // namespace

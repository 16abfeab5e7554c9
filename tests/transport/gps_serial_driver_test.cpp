// The GPS driver over a real pseudo-terminal: noise at the first rate makes
// it hunt to the next (as gpsd does), UBX epochs there lock the rate and come
// out as fixes, and the receiver setup goes out once locked.
#include <gtest/gtest.h>

#include <poll.h>

#include <random>
#include <vector>

#include "drivers/gps/gps_encode.h"
#include "drivers/gps/gps_serial_driver.h"
#include "tests/transport/pty.h"
#include "tests/support/temp_dir.h"

namespace navd::test {
namespace {

class Fixes : public drv::SampleSink {
 public:
  void gps(const drv::GpsReading& r) override { readings.push_back(r); }
  std::vector<drv::GpsReading> readings;
};

std::vector<std::uint8_t> read_all(int fd) {
  std::vector<std::uint8_t> out;
  std::uint8_t buf[4096];
  pollfd p{fd, POLLIN, 0};
  while (::poll(&p, 1, 100) > 0) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;
    out.insert(out.end(), buf, buf + n);
  }
  return out;
}

drv::gps::GpsEpoch epoch(int k) {
  drv::gps::GpsEpoch e;
  e.protocol = drv::gps::GpsProtocol::Ubx;
  e.gps_ns = 1'450'000'000'000'000'000 + k * 100'000'000LL;
  e.lat_rad = 0.9076;
  e.lon_rad = 0.0763;
  e.h_m = 45.0;
  e.alt_msl_m = 0.0;
  e.v_ne_mps = Eigen::Vector2d(1.0, 2.0);
  e.v_d_mps = 0.1;
  e.fix = GpsFix::RtkFixed;
  e.num_sv = 12;
  e.sigma_r_n_m = Eigen::Vector3d(0.02, 0.02, 0.04);
  e.sigma_v_mps = 0.02;
  return e;
}

void poll_all(drv::GpsSerialDriver& d) {
  while (d.poll(50'000'000) == drv::IoStatus::Ok) {
  }
}

TEST(GpsSerialDriver, HuntsFromNoiseToTheRateThatDecodesThenSetsTheReceiverUp) {
  TempDir dir;
  Pty pty;
  pty.link_as(dir.file("gps"));
  drv::SerialConfig line;
  line.path = dir.file("gps");
  drv::gps::GpsDecoderConfig gps;
  gps.protocol = drv::gps::GpsProtocol::Ubx;
  gps.hunt_bauds = {115200, 9600};
  gps.setup = true;
  Fixes out;
  drv::GpsSerialDriver driver(line, gps, true, out);
  driver.open();
  EXPECT_EQ(driver.baud(), 115200);

  // What a 9600-baud receiver looks like at 115200: no sync byte survives.
  std::mt19937 rng(7);
  std::vector<std::uint8_t> noise(drv::gps::BaudHunter::kWindowBytes + 100);
  for (auto& b : noise) {
    do b = static_cast<std::uint8_t>(rng());
    while (b == 0xB5 || b == '$' || b == 0xAA);
  }
  pty.write_master(noise);
  poll_all(driver);
  EXPECT_EQ(driver.baud(), 9600);
  EXPECT_FALSE(driver.locked());
  EXPECT_TRUE(out.readings.empty()) << "noise made a fix";

  std::vector<std::uint8_t> ubx;
  for (int k = 0; ubx.size() < 2 * drv::gps::BaudHunter::kWindowBytes; ++k)
    drv::gps::encode_ubx_nav_pvt(epoch(k), ubx);
  pty.write_master(ubx);
  poll_all(driver);
  EXPECT_TRUE(driver.locked());
  EXPECT_EQ(driver.baud(), 9600);
  ASSERT_GE(out.readings.size(), 10u);
  EXPECT_NEAR(out.readings.back().payload.lat_rad, 0.9076, 1e-9);
  EXPECT_EQ(out.readings.back().payload.fix, GpsFix::RtkFixed);

  ASSERT_TRUE(driver.setup_sent());
  EXPECT_EQ(read_all(pty.master()), drv::gps::ublox_setup(gps, 9600));
}

TEST(GpsSerialDriver, WithoutHuntingTheSetupGoesOutAtOpen) {
  TempDir dir;
  Pty pty;
  pty.link_as(dir.file("gps"));
  drv::SerialConfig line;
  line.path = dir.file("gps");
  line.line.baud = 38400;
  drv::gps::GpsDecoderConfig gps;
  gps.protocol = drv::gps::GpsProtocol::Novatel;
  gps.setup = true;
  Fixes out;
  drv::GpsSerialDriver driver(line, gps, false, out);
  driver.open();
  EXPECT_EQ(driver.baud(), 38400);
  ASSERT_TRUE(driver.setup_sent());
  const std::vector<std::uint8_t> sent = read_all(pty.master());
  EXPECT_EQ(std::string(sent.begin(), sent.end()), drv::gps::novatel_setup(gps));
}

}  // namespace
}  // namespace navd::test

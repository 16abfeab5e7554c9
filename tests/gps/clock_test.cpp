// GpsClock: GPS time to the monotonic clock with and without PPS edges.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "drivers/gps/gps_clock.h"
#include "drivers/gps/gps_time.h"

namespace navd::test {
namespace {

using drv::gps::GpsClock;

constexpr std::int64_t kGps0 = 1'480'000'000LL * kNsPerS;  // some GPS time in 2026
constexpr std::int64_t kMono0 = 12'345'678'901'234LL;      // monotonic at kGps0
constexpr std::int64_t kStep = 100'000'000;                // 10 Hz

// Without PPS the time of validity is exact when, in every window, one epoch
// arrived after exactly the configured latency.
TEST(GpsClock, WithoutPpsMinFilterRecoversTheOffset) {
  const double latency_s = 0.040;
  GpsClock clock(latency_s, 8);
  std::mt19937 rng(3);
  std::uniform_int_distribution<std::int64_t> queue_ns(0, 60'000'000);
  for (int k = 0; k < 200; ++k) {
    const std::int64_t gps = kGps0 + k * kStep;
    const std::int64_t extra = k % 4 == 0 ? 0 : queue_ns(rng);
    const std::int64_t arrival = kMono0 + (gps - kGps0) + 40'000'000 + extra;
    const std::int64_t t = clock.epoch(gps, arrival);
    EXPECT_EQ(t, kMono0 + (gps - kGps0)) << k;
  }
  EXPECT_FALSE(clock.pps_in_use());
  EXPECT_EQ(clock.counters().epochs_coarse, 200u);
}

// The configured latency is what the min filter cannot see: an error in it
// is an error in the time of validity, one for one.
TEST(GpsClock, WithoutPpsLatencyErrorShiftsTheTime) {
  GpsClock clock(0.010, 4);
  const std::int64_t t = clock.epoch(kGps0, kMono0 + 40'000'000);
  EXPECT_EQ(t, kMono0 + 30'000'000);
}

struct PpsRun {
  double max_err_ns = 0.0;
  std::uint64_t pps_epochs = 0;
};

// A monotonic clock running at (1 + drift) against GPS; PPS edges at every
// GPS second; epochs at 10 Hz with 20-80 ms of latency; the configured
// latency off by 150 ms (the coarse offset need only pair edges).
PpsRun run_pps(double drift, int seconds, int edges_until_s) {
  GpsClock clock(0.200, 16);
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::int64_t> latency_ns(20'000'000, 80'000'000);
  auto mono = [drift](std::int64_t gps) {
    return kMono0 + static_cast<std::int64_t>(std::llround((gps - kGps0) * (1.0 + drift)));
  };
  PpsRun r;
  for (int k = 0; k < seconds * 10; ++k) {
    const std::int64_t gps = kGps0 + k * kStep;
    if (k % 10 == 0 && k / 10 < edges_until_s) clock.pps_edge(mono(gps));
    const std::int64_t t = clock.epoch(gps, mono(gps) + latency_ns(rng));
    if (clock.pps_in_use() && k >= 20) {  // from the third second: the rate is measured
      r.max_err_ns = std::max(r.max_err_ns, std::abs(static_cast<double>(t - mono(gps))));
      ++r.pps_epochs;
    }
  }
  return r;
}

TEST(GpsClock, WithPpsTheEdgeIsTheTopOfTheSecond) {
  const PpsRun r = run_pps(0.0, 30, 30);
  EXPECT_EQ(r.pps_epochs, 280u);
  EXPECT_LE(r.max_err_ns, 0.0);
}

TEST(GpsClock, WithPpsTheClockRateIsMeasured) {
  const PpsRun r = run_pps(50e-6, 30, 30);  // a 50 ppm crystal
  EXPECT_EQ(r.pps_epochs, 280u);
  EXPECT_LE(r.max_err_ns, 2.0);  // rounding; without the rate it would be 45 us
}

TEST(GpsClock, FallsBackToTheMinFilterWhenPpsStops) {
  GpsClock clock(0.0, 4);
  for (int k = 0; k < 100; ++k) {
    const std::int64_t gps = kGps0 + k * kStep;
    if (k % 10 == 0 && k < 30) clock.pps_edge(kMono0 + (gps - kGps0));
    clock.epoch(gps, kMono0 + (gps - kGps0) + 50'000'000);
  }
  // Edges at 0, 1, 2 s; PPS kept up to 2 + 2.5 s of arrivals.
  EXPECT_FALSE(clock.pps_in_use());
  EXPECT_EQ(clock.counters().pps_paired, 3u);
  EXPECT_EQ(clock.counters().epochs_pps, 45u);
  EXPECT_EQ(clock.counters().epochs_coarse, 55u);
}

TEST(GpsClock, AnEdgeNearTheHalfSecondIsNotPaired) {
  GpsClock clock(0.0, 4);
  clock.epoch(kGps0, kMono0 + 450'000'000);  // coarse offset 0.45 s too late
  clock.pps_edge(kMono0 + kNsPerS);
  clock.epoch(kGps0 + kStep, kMono0 + kStep + 450'000'000);
  EXPECT_EQ(clock.counters().pps_ambiguous, 1u);
  EXPECT_FALSE(clock.pps_in_use());
}

TEST(GpsClock, ValidatesItsParameters) {
  EXPECT_THROW(GpsClock(0.0, 0), std::invalid_argument);
  EXPECT_THROW(GpsClock(0.0, GpsClock::kMaxWindow + 1), std::invalid_argument);
  EXPECT_THROW(GpsClock(-0.1, 8), std::invalid_argument);
}

}  // namespace
}  // namespace navd::test

#include "drivers/transport/backoff.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "drivers/transport/reconnector.h"
#include "drivers/transport/stream_health.h"

namespace navd::drv {
namespace {

TEST(Backoff, GrowsByTheFactorUpToTheCapAndResets) {
  Backoff b({100, 3.0, 1000});
  std::vector<std::int64_t> got;
  for (int i = 0; i < 6; ++i) got.push_back(b.next());
  EXPECT_EQ(got, (std::vector<std::int64_t>{100, 300, 900, 1000, 1000, 1000}));
  b.reset();
  EXPECT_EQ(b.peek(), 100);
  EXPECT_EQ(b.next(), 100);
  EXPECT_EQ(b.next(), 300);
}

TEST(Backoff, FactorOneKeepsTheInitialDelay) {
  Backoff b({250, 1.0, 250});
  EXPECT_EQ(b.next(), 250);
  EXPECT_EQ(b.next(), 250);
}

TEST(Backoff, RejectsInconsistentConfigs) {
  EXPECT_THROW(Backoff({0, 2.0, 10}), std::invalid_argument);
  EXPECT_THROW(Backoff({100, 2.0, 50}), std::invalid_argument);
  EXPECT_THROW(Backoff({100, 0.5, 1000}), std::invalid_argument);
}

TEST(StreamHealth, StaleBeforeDataAfterSilenceAndAfterALoss) {
  StreamHealth h(1000);
  EXPECT_TRUE(h.stale(0));
  EXPECT_FALSE(h.last_good_ns());
  h.data(5000, 12);
  EXPECT_FALSE(h.stale(5000));
  EXPECT_FALSE(h.stale(6000));
  EXPECT_TRUE(h.stale(6001));
  h.disconnected();
  EXPECT_TRUE(h.stale(5000));
  h.data(7000, 3);
  EXPECT_FALSE(h.stale(7000));
  h.lost();
  EXPECT_TRUE(h.stale(7000));
  EXPECT_EQ(*h.last_good_ns(), 7000);
  EXPECT_EQ(h.counters().reads, 2u);
  EXPECT_EQ(h.counters().bytes, 15u);
  EXPECT_EQ(h.counters().disconnects, 1u);
  EXPECT_THROW(StreamHealth(0), std::invalid_argument);
}

TEST(StreamHealth, VisitsEveryCounterByName) {
  StreamHealth h(1000);
  h.data(1, 4);
  h.timeout();
  h.timeout();
  h.exception();
  h.bad_reply();
  h.disconnected();
  h.reconnect_failed();
  h.reconnected();
  std::vector<std::pair<std::string, std::uint64_t>> seen;
  h.visit_counters([&](const char* n, std::uint64_t v) { seen.emplace_back(n, v); });
  const std::vector<std::pair<std::string, std::uint64_t>> want{
      {"reads", 1},       {"bytes", 4},      {"timeouts", 2},           {"exceptions", 1},
      {"bad_replies", 1}, {"disconnects", 1}, {"reconnects", 1}, {"reconnect_failures", 1}};
  EXPECT_EQ(seen, want);
}

TEST(Reconnector, SchedulesAttemptsOnTheBackoffAndResetsAfterData) {
  StreamHealth h(1'000'000'000);
  Reconnector r({10'000'000, 2.0, 30'000'000}, h);
  EXPECT_TRUE(r.ensure_up(0, [] { return false; }));  // up: nothing attempted
  r.lost(monotonic_ns());
  const std::int64_t first = r.next_attempt_ns();
  int attempts = 0;
  // Not due within a zero timeout: no attempt.
  EXPECT_FALSE(r.ensure_up(0, [&] { return ++attempts, false; }));
  EXPECT_EQ(attempts, 0);
  // Due within the timeout: waits, attempts, fails, schedules 20 ms later.
  EXPECT_FALSE(r.ensure_up(50'000'000, [&] { return ++attempts, false; }));
  EXPECT_EQ(attempts, 1);
  EXPECT_GE(monotonic_ns(), first);
  EXPECT_EQ(r.next_delay_ns(), 30'000'000);  // the delay after the 20 ms one
  EXPECT_TRUE(r.ensure_up(50'000'000, [&] { return ++attempts, true; }));
  EXPECT_EQ(attempts, 2);
  EXPECT_EQ(h.counters().disconnects, 1u);
  EXPECT_EQ(h.counters().reconnect_failures, 1u);
  EXPECT_EQ(h.counters().reconnects, 1u);
  EXPECT_EQ(r.next_delay_ns(), 30'000'000);  // open alone does not reset
  r.delivered();
  EXPECT_EQ(r.next_delay_ns(), 10'000'000);
}

}  // namespace
}  // namespace navd::drv

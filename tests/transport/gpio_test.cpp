#include <gtest/gtest.h>
#include <sys/utsname.h>

#include <stdexcept>

#include "drivers/transport/gpio_edges.h"
#include "drivers/transport/gpio_event.h"
#include "tests/transport/capture_sink.h"

namespace navd::drv {
namespace {

using test::CaptureSink;

TEST(GpioEdgeSource, OpenFailsNamingTheChipLineAndReason) {
  CaptureSink sink;
  GpioConfig cfg;
  cfg.chip = "navd-no-such-chip";
  cfg.line = 17;
  GpioEdgeSource gpio(cfg, sink);
  try {
    gpio.open();
    FAIL() << "opened a GPIO chip that does not exist";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    const std::string prefix = "GPIO chip navd-no-such-chip line 17: open chip: ";
    EXPECT_EQ(msg.substr(0, prefix.size()), prefix) << msg;
    EXPECT_GT(msg.size(), prefix.size()) << "no reason given";
  }
  EXPECT_FALSE(gpio.is_open());
  EXPECT_EQ(gpio.poll(0), IoStatus::Closed);
}

TEST(GpioEdgeSource, DefaultChipIsMissingOnThisMachine) {
  CaptureSink sink;
  GpioEdgeSource gpio(GpioConfig{}, sink);
  EXPECT_THROW(gpio.open(), std::runtime_error);
}

TEST(GpioEdgeSource, ReportsTheClockOfThisKernel) {
  utsname u{};
  ASSERT_EQ(uname(&u), 0);
  const auto want = line_event_clock(u.release);
  ASSERT_TRUE(want) << u.release;
  CaptureSink sink;
  GpioEdgeSource gpio(GpioConfig{}, sink);
  EXPECT_EQ(gpio.event_clock(), *want);
  EXPECT_NE(gpio.clock_note().find(u.release), std::string::npos) << gpio.clock_note();
  EXPECT_NE(gpio.clock_note().find(*want == EventClock::Monotonic ? "on CLOCK_MONOTONIC"
                                                                  : "on CLOCK_REALTIME"),
            std::string::npos)
      << gpio.clock_note();
}

TEST(GpioEvents, KernelReleaseDecidesTheEventClock) {
  EXPECT_EQ(line_event_clock("6.18.44-fc-v1607"), EventClock::Monotonic);
  EXPECT_EQ(line_event_clock("6.1.0-18-amd64"), EventClock::Monotonic);
  EXPECT_EQ(line_event_clock("5.7.0"), EventClock::Monotonic);
  EXPECT_EQ(line_event_clock("5.10.0-rpi"), EventClock::Monotonic);
  EXPECT_EQ(line_event_clock("5.6.19-arch1-1"), EventClock::Realtime);
  EXPECT_EQ(line_event_clock("4.19.0-17-amd64"), EventClock::Realtime);
  EXPECT_EQ(line_event_clock("linux"), std::nullopt);
  EXPECT_EQ(line_event_clock(""), std::nullopt);
}

TEST(GpioEvents, EventTimesAreMovedToTheMonotonicClock) {
  const timespec ts{1'700'000'000, 250'000'000};
  const std::int64_t t = 1'700'000'000'250'000'000;
  EXPECT_EQ(event_time_ns(ts, EventClock::Monotonic, 123), t);
  EXPECT_EQ(event_time_ns(ts, EventClock::Realtime, 1'699'000'000'000'000'000),
            t - 1'699'000'000'000'000'000);
}

TEST(GpioEvents, EdgesBecomeRecordsAndUnknownEventsAreCounted) {
  CaptureSink sink;
  StreamHealth health(2'000'000'000);
  GpioEventReceiver rx(4, 17, EventClock::Monotonic, sink, health);
  gpiod_line_event rise{{12, 500}, GPIOD_LINE_EVENT_RISING_EDGE};
  gpiod_line_event fall{{13, 0}, GPIOD_LINE_EVENT_FALLING_EDGE};
  gpiod_line_event odd{{14, 0}, 7};
  EXPECT_TRUE(rx.receive(rise, 999));
  EXPECT_TRUE(rx.receive(fall, 999));
  EXPECT_FALSE(rx.receive(odd, 999));
  ASSERT_EQ(sink.records.size(), 2u);
  EXPECT_EQ(sink.records[0].stream, 4);
  EXPECT_EQ(sink.records[0].kind, RecordKind::GpioEdge);
  EXPECT_EQ(sink.records[0].t_ns, 12'000'000'500);
  EXPECT_EQ(sink.records[0].bytes, (std::vector<std::uint8_t>{17, 0, 0, 0, 1}));
  EXPECT_EQ(sink.records[1].t_ns, 13'000'000'000);
  EXPECT_EQ(sink.records[1].bytes, (std::vector<std::uint8_t>{17, 0, 0, 0, 2}));
  EXPECT_EQ(rx.bad_events(), 1u);
  EXPECT_EQ(health.counters().reads, 2u);
  EXPECT_FALSE(health.stale(13'000'000'000));

  GpioEventReceiver old(4, 17, EventClock::Realtime, sink, health);
  EXPECT_TRUE(old.receive(rise, 2'000'000'000));
  EXPECT_EQ(sink.records.back().t_ns, 10'000'000'500);
}

}  // namespace
}  // namespace navd::drv

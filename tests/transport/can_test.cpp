#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <stdexcept>

#include "drivers/transport/can_receiver.h"
#include "drivers/transport/can_socket.h"
#include "tests/transport/capture_sink.h"

namespace navd::drv {
namespace {

using test::CaptureSink;

can_frame frame(std::uint32_t id, std::initializer_list<std::uint8_t> data) {
  can_frame f{};
  f.can_id = id;
  f.len = static_cast<std::uint8_t>(data.size());
  std::copy(data.begin(), data.end(), f.data);
  return f;
}

TEST(CanSocket, OpenFailsNamingTheInterfaceAndTheReason) {
  CaptureSink sink;
  CanConfig cfg;
  cfg.interface = "navdcan7";
  CanSocket can(cfg, sink);
  try {
    can.open();
    FAIL() << "opened a CAN interface that does not exist";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    // No CAN in this kernel: the socket itself fails; with CAN, the lookup.
    const std::string no_can = "CAN interface navdcan7: socket(PF_CAN, SOCK_RAW, CAN_RAW): " +
                               std::string(std::strerror(EAFNOSUPPORT));
    const std::string no_if = "CAN interface navdcan7: SIOCGIFINDEX: " +
                              std::string(std::strerror(ENODEV));
    EXPECT_TRUE(msg == no_can || msg == no_if) << msg;
  }
  EXPECT_FALSE(can.is_open());
  EXPECT_EQ(can.poll(0), IoStatus::Closed);
}

TEST(CanSocket, InterfaceNamesAreValidated) {
  CaptureSink sink;
  CanConfig cfg;
  cfg.interface = "";
  EXPECT_THROW(CanSocket(cfg, sink), std::invalid_argument);
  cfg.interface = "a-name-far-too-long-for-ifnamsiz";
  EXPECT_THROW(CanSocket(cfg, sink), std::invalid_argument);
}

TEST(CanFrames, ErrorClassesAreClassified) {
  EXPECT_EQ(classify_can_frame(0x123), CanFrameStatus::Data);
  EXPECT_EQ(classify_can_frame(0x1abcdef0 | CAN_EFF_FLAG), CanFrameStatus::Data);
  EXPECT_EQ(classify_can_frame(0x123 | CAN_RTR_FLAG), CanFrameStatus::Data);
  EXPECT_EQ(classify_can_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF), CanFrameStatus::BusOff);
  EXPECT_EQ(classify_can_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF | CAN_ERR_RESTARTED),
            CanFrameStatus::BusOff);
  EXPECT_EQ(classify_can_frame(CAN_ERR_FLAG | CAN_ERR_RESTARTED), CanFrameStatus::Restarted);
  for (std::uint32_t c : {CAN_ERR_CRTL, CAN_ERR_PROT, CAN_ERR_ACK, CAN_ERR_TRX, CAN_ERR_TX_TIMEOUT})
    EXPECT_EQ(classify_can_frame(CAN_ERR_FLAG | c), CanFrameStatus::Error) << c;
  // The class bits mean nothing without CAN_ERR_FLAG.
  EXPECT_EQ(classify_can_frame(CAN_ERR_BUSOFF), CanFrameStatus::Data);
}

TEST(CanReceiver, FramesAreRecordedExactlyAndErrorFramesCounted) {
  CaptureSink sink;
  StreamHealth health(1'000'000'000);
  CanReceiver rx(2, sink, health);

  // An ADC scan frame: counter 0x0102 LE, then channels 0..2.
  const can_frame data = frame(0x180, {0x02, 0x01, 0x10, 0x80, 0x20, 0x80, 0x30, 0x80});
  EXPECT_EQ(rx.receive(data, 1'000), CanFrameStatus::Data);
  ASSERT_EQ(sink.records.size(), 1u);
  EXPECT_EQ(sink.records[0].stream, 2);
  EXPECT_EQ(sink.records[0].kind, RecordKind::CanFrame);
  EXPECT_EQ(sink.records[0].t_ns, 1'000);
  EXPECT_EQ(sink.records[0].bytes, (std::vector<std::uint8_t>{0x80, 0x01, 0, 0, 8, 0, 0x02, 0x01,
                                                              0x10, 0x80, 0x20, 0x80, 0x30, 0x80}));
  const auto view = as_can(sink.records[0].view());
  ASSERT_TRUE(view);
  EXPECT_EQ(view->can_id, 0x180u);
  EXPECT_FALSE(health.stale(1'000));

  const can_frame ext = frame(0x18ff0010 | CAN_EFF_FLAG, {0x40, 0xe2, 0x01, 0x00});
  EXPECT_EQ(rx.receive(ext, 2'000), CanFrameStatus::Data);
  EXPECT_EQ(as_can(sink.records[1].view())->can_id, 0x18ff0010u | CAN_EFF_FLAG);
  EXPECT_EQ(as_can(sink.records[1].view())->length, 4);

  // Bus-off: recorded as read (the navlog keeps it), counted, stream stale.
  can_frame busoff = frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(rx.receive(busoff, 3'000), CanFrameStatus::BusOff);
  EXPECT_TRUE(health.stale(3'000));
  EXPECT_EQ(as_can(sink.records[2].view())->can_id, CAN_ERR_FLAG | CAN_ERR_BUSOFF);

  can_frame restarted = frame(CAN_ERR_FLAG | CAN_ERR_RESTARTED, {0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(rx.receive(restarted, 4'000), CanFrameStatus::Restarted);
  EXPECT_TRUE(health.stale(4'000));  // until data flows again
  can_frame warning = frame(CAN_ERR_FLAG | CAN_ERR_CRTL, {0, CAN_ERR_CRTL_RX_WARNING, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(rx.receive(warning, 5'000), CanFrameStatus::Error);
  EXPECT_EQ(rx.receive(data, 6'000), CanFrameStatus::Data);
  EXPECT_FALSE(health.stale(6'000));

  can_frame bad = data;
  bad.len = 15;  // no conforming kernel sends this
  EXPECT_EQ(rx.receive(bad, 7'000), CanFrameStatus::Data);
  EXPECT_EQ(as_can(sink.records.back().view())->length, 8);

  std::map<std::string, std::uint64_t> c;
  rx.visit_counters([&](const char* n, std::uint64_t v) { c[n] = v; });
  EXPECT_EQ(c, (std::map<std::string, std::uint64_t>{
                   {"error_frames", 3}, {"bus_off", 1}, {"restarts", 1}, {"bad_frames", 1}}));
  EXPECT_EQ(health.counters().reads, 4u);
  EXPECT_EQ(health.counters().bytes, 8u + 4u + 8u + 8u);
  EXPECT_EQ(sink.records.size(), 7u);
}

}  // namespace
}  // namespace navd::drv

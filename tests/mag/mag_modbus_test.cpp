// The analog fluxgate behind a Modbus ADC module: counts to nT, the rails,
// the blocks that are not ours, the times.
#include "drivers/mag/mag_modbus.h"

#include <gtest/gtest.h>

#include "drivers/raw_record.h"
#include "tests/mag/mag_test_util.h"

namespace navd::drv {
namespace {

using Counters = std::map<std::string, std::uint64_t>;
using test::MagCollector;
using test::nonzero_counters;

constexpr std::uint16_t kStream = 2;

MagDecoderConfig modbus_config(MagAdcCoding coding = MagAdcCoding::TwosComplement) {
  MagDecoderConfig c;
  c.transport = MagTransport::Modbus;
  c.stream = kStream;
  c.latency_ns = 3000000;
  c.modbus.unit = 7;
  c.modbus.first_register = 100;
  c.modbus.coding = coding;
  c.modbus.full_scale_V = 10.0;
  c.modbus.scale_nT_per_V = Eigen::Vector3d(10000.0, 10000.0, -5000.0);
  c.modbus.offset_nT = Eigen::Vector3d(0.0, 100.0, -50.0);
  return c;
}

std::vector<std::uint8_t> block(std::vector<std::uint16_t> regs, std::uint8_t unit = 7,
                                std::uint16_t address = 100, std::uint8_t function = 4) {
  std::vector<std::uint8_t> p;
  encode_modbus(function, unit, address, regs.data(), regs.size(), p);
  return p;
}

std::vector<MagReading> decode(const MagDecoderConfig& c, const std::vector<std::uint8_t>& payload,
                               Counters* counters = nullptr, std::int64_t t_ns = 1000000000) {
  ModbusMagDecoder d(c);
  MagCollector sink;
  d.feed(test::record(kStream, RecordKind::ModbusRegisters, t_ns, payload), sink);
  if (counters) *counters = nonzero_counters(d);
  return sink.out;
}

TEST(ModbusMag, TwosComplementCountsToNanotesla) {
  // +5 V, -5 V, +2.5 V: 10000 * 5, 10000 * -5 + 100, -5000 * 2.5 - 50.
  Counters counters;
  const auto out = decode(modbus_config(), block({16384, 0xC000, 8192}), &counters);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].payload.B_m_nT, Eigen::Vector3d(50000.0, -49900.0, -12550.0));
  EXPECT_EQ(out[0].meta.flags, 0u);
  EXPECT_EQ(counters, (Counters{{"blocks", 1}, {"samples", 1}}));
}

TEST(ModbusMag, OffsetBinaryCountsToNanotesla) {
  const auto out =
      decode(modbus_config(MagAdcCoding::OffsetBinary), block({49152, 16384, 32768 + 8192}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].payload.B_m_nT, Eigen::Vector3d(50000.0, -49900.0, -12550.0));
}

TEST(ModbusMag, AxisAtARailIsSaturated) {
  struct Case {
    MagAdcCoding coding;
    std::uint16_t reg;
    bool saturated;
  } cases[] = {
      {MagAdcCoding::TwosComplement, 0x7FFF, true},  {MagAdcCoding::TwosComplement, 0x8000, true},
      {MagAdcCoding::TwosComplement, 0x7FFE, false}, {MagAdcCoding::TwosComplement, 0x0000, false},
      {MagAdcCoding::OffsetBinary, 0x0000, true},    {MagAdcCoding::OffsetBinary, 0xFFFF, true},
      {MagAdcCoding::OffsetBinary, 0x0001, false},   {MagAdcCoding::OffsetBinary, 0x8000, false},
  };
  for (const Case& c : cases) {
    for (int axis = 0; axis < 3; ++axis) {
      SCOPED_TRACE(::testing::Message() << "reg " << c.reg << " axis " << axis);
      std::vector<std::uint16_t> regs(3, 0x1000);
      regs[axis] = c.reg;
      Counters counters;
      const auto out = decode(modbus_config(c.coding), block(regs), &counters);
      ASSERT_EQ(out.size(), 1u);
      EXPECT_EQ(out[0].meta.flags, c.saturated ? std::uint32_t{kSaturated} : 0u);
      EXPECT_EQ(counters.count("saturated"), c.saturated ? 1u : 0u);
    }
  }
}

TEST(ModbusMag, FourChannelsReadTheTemperatureChannelWithoutFlaggingIt) {
  MagDecoderConfig c = modbus_config();
  c.modbus.channels = 4;
  const auto out = decode(c, block({16384, 0xC000, 8192, 0x7FFF}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].payload.B_m_nT, Eigen::Vector3d(50000.0, -49900.0, -12550.0));
  EXPECT_EQ(out[0].meta.flags, 0u);
  Counters counters;  // a 3-register block is not the configured 4-channel one
  EXPECT_TRUE(decode(c, block({1, 2, 3}), &counters).empty());
  EXPECT_EQ(counters, (Counters{{"unexpected_blocks", 1}}));
}

TEST(ModbusMag, BlocksNotOfTheConfiguredLayoutAreCountedAndDropped) {
  const std::vector<std::uint16_t> regs{1, 2, 3};
  for (const auto& payload :
       {block(regs, 8), block(regs, 7, 101), block(regs, 7, 100, 3), block({1, 2, 3, 4})}) {
    Counters counters;
    EXPECT_TRUE(decode(modbus_config(), payload, &counters).empty());
    EXPECT_EQ(counters, (Counters{{"unexpected_blocks", 1}}));
  }
  Counters counters;  // too short for the record layout itself
  EXPECT_TRUE(decode(modbus_config(), {4, 7, 100}, &counters).empty());
  EXPECT_EQ(counters, (Counters{{"ignored_records", 1}}));
}

TEST(ModbusMag, TimesAndStale) {
  ModbusMagDecoder d(modbus_config());
  MagCollector sink;
  const auto p = block({1, 2, 3});
  d.feed(test::record(kStream, RecordKind::ModbusRegisters, 1000000000, p), sink);
  d.mark_stale(1050000000);
  d.feed(test::record(kStream, RecordKind::ModbusRegisters, 1100000000, p), sink);
  d.feed(test::record(kStream, RecordKind::ModbusRegisters, 1150000000, p), sink);
  ASSERT_EQ(sink.out.size(), 3u);
  EXPECT_EQ(sink.out[0].meta.t_valid_ns, 1000000000 - 3000000);
  EXPECT_EQ(sink.out[0].meta.t_arrival_ns, 1000000000);
  EXPECT_EQ(sink.out[1].meta.flags, std::uint32_t{kStale});
  EXPECT_EQ(sink.out[2].meta.flags, 0u);
  EXPECT_EQ(sink.out[2].meta.seq, 2u);
  EXPECT_EQ(nonzero_counters(d), (Counters{{"blocks", 3}, {"samples", 3}, {"stale", 1}}));
}

}  // namespace
}  // namespace navd::drv

namespace navd::drv {
namespace {

TEST(ModbusMag, FourthChannelIsTheTemperatureThreeChannelsHaveNone) {
  MagDecoderConfig c = modbus_config();
  c.modbus.channels = 4;
  c.modbus.temperature_C_per_V = 100.0;
  c.modbus.temperature_offset_C = -10.0;
  // 0.25 V on the fourth channel (819.2 counts of 10 V / 32768): 100 * 0.25 - 10 = 15 degC.
  const auto out = decode(c, block({0, 0, 0, 819}));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].payload.has_temperature);
  EXPECT_NEAR(out[0].payload.temp_C, 100.0 * 819 * 10.0 / 32768.0 - 10.0, 1e-12);
  const auto three = decode(modbus_config(), block({0, 0, 0}));
  ASSERT_EQ(three.size(), 1u);
  EXPECT_FALSE(three[0].payload.has_temperature);
}

}  // namespace
}  // namespace navd::drv

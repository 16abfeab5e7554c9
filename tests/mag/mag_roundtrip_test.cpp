// Encoder then decoder, per transport: the field comes back within the
// format's resolution (ASCII 0.01 nT, CAN 0.02 nT, Modbus one count), the
// sensor's counter without gaps.
#include <gtest/gtest.h>

#include <random>

#include "drivers/mag/mag_decoder.h"
#include "drivers/mag/mag_encode.h"
#include "tests/mag/mag_test_util.h"

namespace navd::drv {
namespace {

using test::MagCollector;
using test::nonzero_counters;

std::vector<Eigen::Vector3d> random_fields(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-99999.0, 99999.0);
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < n; ++i) v.emplace_back(u(rng), u(rng), u(rng));
  return v;
}

void expect_round_trip(const std::vector<Eigen::Vector3d>& in, const MagCollector& sink,
                       const Eigen::Vector3d& tol_nT) {
  ASSERT_EQ(sink.out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d err = (sink.out[i].payload.B_m_nT - in[i]).cwiseAbs();
    EXPECT_TRUE((err.array() <= tol_nT.array()).all()) << i << ": " << err.transpose();
    EXPECT_EQ(sink.out[i].meta.flags, 0u) << i;
  }
}

constexpr int kN = 2000;

TEST(MagRoundTrip, AsciiWithinHalfAHundredthOfANanotesla) {
  MagDecoderConfig c;
  c.transport = MagTransport::Serial;
  const auto decoder = make_mag_decoder(c);
  MagCollector sink;
  const auto in = random_fields(kN);
  std::vector<std::uint8_t> bytes;
  for (int i = 0; i < kN; ++i) {
    // The counter wraps during the run; odd samples carry no temperature.
    encode_mag_ascii(in[i], static_cast<std::uint16_t>(65000 + i), i % 2 ? NAN : -12.345, bytes);
    decoder->feed(test::record(c.stream, RecordKind::SerialBytes, i, bytes), sink);
  }
  expect_round_trip(in, sink, Eigen::Vector3d::Constant(0.005 + 1e-9));
  EXPECT_EQ(nonzero_counters(*decoder),
            (std::map<std::string, std::uint64_t>{{"frames", kN}, {"samples", kN}}));
}

TEST(MagRoundTrip, AsciiClipsToItsFieldWidth) {
  std::vector<std::uint8_t> bytes;
  encode_mag_ascii(Eigen::Vector3d(2e6, -2e6, 0.004), 1, 1234.5, bytes);
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()).substr(0, 43),
            "$MAGXYZ,1,999999.99,-999999.99,0.00,999.99*");
}

TEST(MagRoundTrip, CanWithinHalfItsLsb) {
  for (bool extended : {false, true}) {
    MagDecoderConfig c;
    c.transport = MagTransport::Can;
    c.can.extended = extended;
    const auto decoder = make_mag_decoder(c);
    MagCollector sink;
    const auto in = random_fields(kN);
    std::array<std::vector<std::uint8_t>, 2> frames;
    for (int i = 0; i < kN; ++i) {
      encode_mag_can(c.can, in[i], static_cast<std::uint16_t>(i), 25.0, c.range_nT, frames);
      for (const auto& f : frames)
        decoder->feed(test::record(c.stream, RecordKind::CanFrame, i, f), sink);
    }
    expect_round_trip(in, sink, Eigen::Vector3d::Constant(0.01 + 1e-9));
    EXPECT_EQ(nonzero_counters(*decoder),
              (std::map<std::string, std::uint64_t>{{"frames", 2 * kN}, {"samples", kN}}));
  }
}

TEST(MagRoundTrip, ModbusWithinHalfACount) {
  for (MagAdcCoding coding : {MagAdcCoding::TwosComplement, MagAdcCoding::OffsetBinary}) {
    for (int channels : {3, 4}) {
      MagDecoderConfig c;
      c.transport = MagTransport::Modbus;
      c.modbus.coding = coding;
      c.modbus.channels = channels;
      c.modbus.full_scale_V = 5.0;
      c.modbus.scale_nT_per_V = Eigen::Vector3d(21000.0, -20500.0, 20000.0);
      c.modbus.offset_nT = Eigen::Vector3d(150.0, -75.0, 0.0);
      const auto decoder = make_mag_decoder(c);
      MagCollector sink;
      const auto in = random_fields(kN);
      std::vector<std::uint8_t> payload;
      for (int i = 0; i < kN; ++i) {
        encode_mag_modbus(c.modbus, in[i], payload, 1.25);
        decoder->feed(test::record(c.stream, RecordKind::ModbusRegisters, i, payload), sink);
      }
      const Eigen::Vector3d half_count =
          c.modbus.scale_nT_per_V.cwiseAbs() * c.modbus.full_scale_V / 65536.0;
      expect_round_trip(in, sink, half_count * (1 + 1e-9));
    }
  }
}

TEST(MagRoundTrip, ModbusBeyondTheRailsIsClippedAndSaturated) {
  MagDecoderConfig c;
  c.transport = MagTransport::Modbus;
  const auto regs = mag_registers(c.modbus, Eigen::Vector3d(2e5, -2e5, 0.0));
  EXPECT_EQ(regs[0], 0x7FFF);
  EXPECT_EQ(regs[1], 0x8000);
  const auto decoder = make_mag_decoder(c);
  MagCollector sink;
  std::vector<std::uint8_t> payload;
  encode_mag_modbus(c.modbus, Eigen::Vector3d(2e5, 0.0, 0.0), payload);
  decoder->feed(test::record(c.stream, RecordKind::ModbusRegisters, 0, payload), sink);
  ASSERT_EQ(sink.out.size(), 1u);
  EXPECT_EQ(sink.out[0].meta.flags, std::uint32_t{kSaturated});
}

}  // namespace
}  // namespace navd::drv

// The register-mapped devices end to end over a real transport, a libmodbus
// TCP server on 127.0.0.1 playing the device: the ADC card, its registers
// filled by the simulator's encoder as the card's ring advances
// (ModbusClient -> DecodingSink -> AdcImuDecoder hands on every scan once, in
// order, with the physical values the encoder was given, within a count; a
// silent card marks the stream stale without inventing a sample), and the
// analog fluxgate's ADC module.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/units.h"
#include "drivers/decoding_sink.h"
#include "drivers/imu/adc_card_poll.h"
#include "drivers/imu/adc_imu_decoder.h"
#include "drivers/imu/adc_imu_encoder.h"
#include "drivers/mag/mag_encode.h"
#include "drivers/mag/mag_modbus.h"
#include "drivers/transport/modbus_client.h"
#include "tests/transport/capture_sink.h"
#include "tests/transport/modbus_server.h"

namespace navd::test {
namespace {

constexpr std::uint32_t kSerial = 4711;
constexpr int kScans = 120;

// Linear polynomials: +-4 g and +-100 deg/s over +-10 V.
drv::ImuCalibration linear_calibration() {
  drv::ImuCalibration cal;
  cal.serial = kSerial;
  cal.has_paper = true;
  for (int i = 0; i < 3; ++i) {
    cal.accel[i].c.assign(12, 0.0);
    cal.accel[i].c[1] = 0.4 * kG0_mps2;
    cal.accel[i].covariance = Eigen::MatrixXd::Identity(12, 12) * 1e-12;
    cal.gyro[i].c.assign(9, 0.0);
    cal.gyro[i].c[1] = 10.0 * M_PI / 180.0;
    cal.gyro[i].covariance = Eigen::MatrixXd::Identity(9, 9) * 1e-12;
    cal.accel_temp[i] = cal.gyro_temp[i] = {25.0, 10.0};
  }
  cal.has_accel_temp = cal.has_gyro_temp = true;
  return cal;
}

ImuSample sample(int k, double rate_hz) {
  ImuSample s;
  s.t_ns = static_cast<std::int64_t>(std::llround(k * 1e9 / rate_hz));
  const double t = k / rate_hz;
  s.w_ib_b_radps = {0.1 * std::sin(t), -0.05, 0.2 * std::cos(2 * t)};
  s.f_b_mps2 = {0.5 * std::sin(3 * t), 0.2, -9.81};
  s.has_temperature = true;
  s.temp_a_C = {21.0, 22.0, 23.0};
  return s;
}

class Collect : public drv::SampleSink {
 public:
  void imu(const drv::ImuReading& r) override { readings.push_back(r); }
  std::vector<drv::ImuReading> readings;
};

TEST(AdcCardDriver, ModbusTcpRingReadsDecodeEveryScanOnce) {
  drv::AdcImuConfig card;
  const drv::ImuCalibration cal = linear_calibration();
  // The card's register images, one per ring read (every 3 scans).
  drv::AdcEncoderOptions opt;
  opt.scans_per_read = 3;
  drv::AdcImuEncoder encoder(card, cal, opt);
  CaptureSink images;
  std::vector<ImuSample> truth;
  for (int k = 0; k < kScans; ++k) {
    truth.push_back(sample(k, card.scan_rate_hz));
    encoder.push(truth.back(), images);
  }
  encoder.finish(images);
  std::vector<std::vector<std::uint16_t>> reads;
  for (const CapturedRecord& r : images.records) {
    const auto b = drv::as_modbus(r.view());
    if (!b || b->address != drv::adc::kNewestRegister) continue;
    reads.emplace_back(b->count);
    for (std::size_t i = 0; i < b->count; ++i) reads.back()[i] = b->reg(i);
  }
  ASSERT_GE(reads.size(), 39u);

  std::vector<std::uint16_t> map(drv::adc::kRingRegister + drv::adc::kSlotRegisters * card.ring_size);
  map[0] = kSerial >> 16;
  map[1] = kSerial & 0xffff;
  ModbusServer server({}, map, {});
  server.start();
  drv::ModbusConfig link;
  link.link = drv::ModbusTcpLink{"127.0.0.1", server.port()};
  link.response_timeout_ns = 200'000'000;
  drv::AdcImuDecoder decoder(card, cal);
  Collect out;
  drv::DecodingSink joint(decoder, out);
  drv::ModbusClient client(link, joint);
  client.open();
  ASSERT_EQ(drv::read_adc_serial(client), drv::ReadResult::Ok);
  EXPECT_EQ(decoder.device_check(), drv::AdcImuDecoder::DeviceCheck::Match);
  // Polled as fast as the transport answers, far faster than the card
  // scans: scan times come out clamped, the values must not suffer.
  for (const auto& regs : reads) {
    server.set_input(drv::adc::kNewestRegister, regs);
    ASSERT_EQ(drv::poll_adc_card(client, card, decoder, 0), drv::ReadResult::Ok)
        << client.last_error();
  }
  ASSERT_GE(out.readings.size() + 2, truth.size());
  const double count_a = 20.0 / 65536 * 0.4 * kG0_mps2, count_g = 20.0 / 65536 * 10.0 * M_PI / 180;
  for (std::size_t i = 0; i < out.readings.size(); ++i) {
    const drv::ImuReading& r = out.readings[i];
    EXPECT_EQ(r.meta.seq, i);
    EXPECT_LE((r.payload.f_b_mps2 - truth[i].f_b_mps2).cwiseAbs().maxCoeff(), count_a) << i;
    EXPECT_LE((r.payload.w_ib_b_radps - truth[i].w_ib_b_radps).cwiseAbs().maxCoeff(), count_g) << i;
    EXPECT_NEAR(r.payload.temp_a_C.z(), 23.0, 0.01);
  }

  // The card stops answering: the read times out, the decoder is told, and
  // the next scan that does arrive carries the stale flag.
  server.set_silent(true);
  EXPECT_EQ(drv::poll_adc_card(client, card, decoder, 1), drv::ReadResult::Timeout);
  const std::size_t before = out.readings.size();
  server.set_silent(false);
  std::vector<std::uint16_t> next = reads.back();
  for (int k = 0; k < card.ring_size; ++k) {
    const std::size_t base = 1 + drv::adc::kSlotRegisters * k;
    next[base] = static_cast<std::uint16_t>(next[base] + card.ring_size);
  }
  next[0] = static_cast<std::uint16_t>(next[0] + card.ring_size);
  server.set_input(drv::adc::kNewestRegister, next);
  ASSERT_EQ(drv::poll_adc_card(client, card, decoder, 2), drv::ReadResult::Ok) << client.last_error();
  ASSERT_GT(out.readings.size(), before) << "no scan after the card came back";
  EXPECT_TRUE(out.readings[before].meta.flags & drv::kStale);
}

class MagOut : public drv::SampleSink {
 public:
  void mag(const drv::MagReading& r) override { readings.push_back(r); }
  std::vector<drv::MagReading> readings;
};

TEST(FluxgateModule, ModbusTcpPollsDecodeToNanotesla) {
  drv::MagDecoderConfig cfg;
  cfg.transport = drv::MagTransport::Modbus;
  cfg.modbus.first_register = 10;
  const std::vector<Eigen::Vector3d> fields = {
      {18500.0, -250.0, 45000.0}, {-3000.5, 12000.25, -44000.0}, {99000.0, 0.0, -99000.0}};
  std::vector<std::uint16_t> map(13, 0);
  ModbusServer server({}, map, {});
  server.start();
  drv::ModbusConfig link;
  link.link = drv::ModbusTcpLink{"127.0.0.1", server.port()};
  link.stream = cfg.stream;
  drv::ModbusMagDecoder decoder(cfg);
  MagOut out;
  drv::DecodingSink joint(decoder, out);
  drv::ModbusClient client(link, joint);
  client.open();
  for (const Eigen::Vector3d& B : fields) {
    const auto regs = drv::mag_registers(cfg.modbus, B);
    server.set_input(cfg.modbus.first_register, {regs[0], regs[1], regs[2]});
    ASSERT_EQ(drv::poll_registers(client, cfg.modbus.first_register, cfg.modbus.channels, decoder, 0),
              drv::ReadResult::Ok)
        << client.last_error();
  }
  ASSERT_EQ(out.readings.size(), fields.size());
  // Half a count: 10000 nT/V over +-10 V in 16 bits.
  const double half_count_nT = 0.5 * 10000.0 * 10.0 / 32768.0;
  for (std::size_t i = 0; i < fields.size(); ++i)
    EXPECT_LE((out.readings[i].payload.B_m_nT - fields[i]).cwiseAbs().maxCoeff(), half_count_nT) << i;
}

}  // namespace
}  // namespace navd::test

#include "drivers/imu/adc_imu_encoder.h"

#include <algorithm>
#include <stdexcept>

namespace navd::drv {
namespace {

ImuSample lerp(const ImuSample& a, const ImuSample& b, double alpha) {
  ImuSample s = a;
  s.w_ib_b_radps += alpha * (b.w_ib_b_radps - a.w_ib_b_radps);
  s.f_b_mps2 += alpha * (b.f_b_mps2 - a.f_b_mps2);
  if (a.has_temperature && b.has_temperature) s.temp_a_C += alpha * (b.temp_a_C - a.temp_a_C);
  return s;
}

void put_le16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}

}  // namespace

AdcImuEncoder::AdcImuEncoder(const AdcImuConfig& config, const ImuCalibration& cal,
                             const AdcEncoderOptions& options)
    : config_(config),
      options_(options),
      calibrator_(cal, config),
      serial_(options.serial.value_or(cal.serial)),
      tau_s_(config.channel_instants_s()),
      delay_ns_(s_to_ns(config.scan_duration_s() + options.read_latency_s)),
      image_(adc::kRingRegister + adc::kSlotRegisters * config.ring_size, adc::kMidScale),
      counter_(options.first_counter) {
  const int K = config.ring_size;
  if (options.scans_per_read < 1 || options.scans_per_read > K)
    throw std::invalid_argument("ADC encoder: scans_per_read must be 1..ring_size (" +
                                std::to_string(K) + "), or scans are lost");
  if (options.read_latency_s < 0 || options.can_frame_period_s < 0 || options.can_id_period_s <= 0)
    throw std::invalid_argument("ADC encoder: latencies and periods must be >= 0");
  image_[adc::kSerialRegister] = static_cast<std::uint16_t>(serial_ >> 16);
  image_[adc::kSerialRegister + 1] = static_cast<std::uint16_t>(serial_);
  // Power-up slots hold a counter K older than the first scan, so a reader
  // sees them outside the ring's window.
  for (int j = 0; j < K; ++j)
    image_[adc::kRingRegister + adc::kSlotRegisters * j] =
        static_cast<std::uint16_t>(options.first_counter - K);
  image_[adc::kNewestRegister] = static_cast<std::uint16_t>(options.first_counter - K);
}

bool AdcImuEncoder::scan_counts(const ImuSample& s0, const ImuSample& s1,
                                std::array<std::uint16_t, adc::kChannels>& counts) const {
  const double T_s = ns_to_s(s1.t_ns - s0.t_ns);
  std::array<double, adc::kChannels> v, at, vm;
  bool ok = true;
  for (int ch = 0; ch < adc::kChannels; ++ch) {
    ok &= calibrator_.to_volts(lerp(s0, s1, tau_s_[ch] / T_s), at);
    v[ch] = at[ch];
  }
  calibrator_.add_charge_injection(v, vm);
  for (int ch = 0; ch < adc::kChannels; ++ch)
    counts[ch] = adc::volts_to_counts(vm[ch], config_.full_scale_V);
  return ok;
}

void AdcImuEncoder::push(const ImuSample& s, RecordSink& out) {
  if (!prev_) {
    queue_serial(s.t_ns);
  } else {
    encode_scan(*prev_, s, out);
  }
  before_ = prev_;
  prev_ = s;
}

void AdcImuEncoder::finish(RecordSink& out) {
  if (prev_) {
    // The last scan's later channels: extrapolated from the last two samples.
    const ImuSample next = before_ ? lerp(*before_, *prev_, 2.0) : *prev_;
    ImuSample at_next = next;
    at_next.t_ns = prev_->t_ns + (before_ ? prev_->t_ns - before_->t_ns
                                          : s_to_ns(1.0 / config_.scan_rate_hz));
    encode_scan(*prev_, at_next, out);
    prev_.reset();
    before_.reset();
  }
  flush(INT64_MAX, out);
}

void AdcImuEncoder::queue_serial(std::int64_t t_ns) {
  if (options_.transport == AdcEncoderOptions::Transport::Modbus) {
    encode_modbus(4, options_.unit, adc::kSerialRegister, image_.data() + adc::kSerialRegister, 2,
                  bytes_);
    queue(t_ns, config_.card_stream, RecordKind::ModbusRegisters);
    return;
  }
  std::uint8_t data[4];
  put_le16(data, static_cast<std::uint16_t>(serial_));
  put_le16(data + 2, static_cast<std::uint16_t>(serial_ >> 16));
  encode_can(config_.can_base_id + adc::kCanIdFrameOffset, data, 4, 0, bytes_);
  queue(t_ns, config_.card_stream, RecordKind::CanFrame);
  next_id_ns_ = t_ns + s_to_ns(options_.can_id_period_s);
}

void AdcImuEncoder::encode_scan(const ImuSample& s0, const ImuSample& s1, RecordSink& out) {
  std::array<std::uint16_t, adc::kChannels> counts;
  if (!scan_counts(s0, s1, counts)) ++unreachable_;
  const std::int64_t t = s0.t_ns;
  flush(t, out);
  if (config_.use_data_ready) {
    encode_gpio(options_.data_ready_line, true, bytes_);
    queue(t, config_.data_ready_stream, RecordKind::GpioEdge);
  }
  if (options_.transport == AdcEncoderOptions::Transport::Modbus) {
    // The card writes its slots in turn, whatever the 16-bit counter says.
    const int slot = adc::kRingRegister +
                     adc::kSlotRegisters * static_cast<int>(scans_ % config_.ring_size);
    image_[slot] = counter_;
    for (int ch = 0; ch < adc::kChannels; ++ch) image_[slot + 1 + ch] = counts[ch];
    image_[adc::kNewestRegister] = counter_;
    if ((scans_ + 1) % options_.scans_per_read == 0) {
      encode_modbus(4, options_.unit, adc::kNewestRegister, image_.data() + adc::kNewestRegister,
                    adc::ring_read_count(config_.ring_size), bytes_);
      queue(t + delay_ns_, config_.card_stream, RecordKind::ModbusRegisters);
    }
  } else {
    if (t >= next_id_ns_) queue_serial(t);
    std::array<std::array<std::uint8_t, 8>, adc::kCanDataFrames> frames;
    can_frames(counter_, counts, frames);
    for (int i = 0; i < adc::kCanDataFrames; ++i) {
      encode_can(config_.can_base_id + i, frames[i].data(), 8, 0, bytes_);
      queue(t + delay_ns_ + s_to_ns(i * options_.can_frame_period_s), config_.card_stream,
            RecordKind::CanFrame);
    }
  }
  ++counter_;
  ++scans_;
}

void AdcImuEncoder::can_frames(std::uint16_t counter,
                               const std::array<std::uint16_t, adc::kChannels>& c,
                               std::array<std::array<std::uint8_t, 8>, adc::kCanDataFrames>& f) {
  for (int i = 0; i < adc::kCanDataFrames; ++i) {
    f[i].fill(0);
    put_le16(f[i].data(), counter);
    for (int k = 0; k < adc::kCanChannelsPerFrame; ++k) {
      const int ch = adc::kCanChannelsPerFrame * i + k;
      if (ch < adc::kChannels) put_le16(f[i].data() + 2 + 2 * k, c[ch]);
    }
  }
}

void AdcImuEncoder::queue(std::int64_t t_ns, std::uint16_t stream, RecordKind kind) {
  // Time order across streams: a read can be due after the next scan's edge.
  const auto at = std::upper_bound(pending_.begin(), pending_.end(), t_ns,
                                   [](std::int64_t t, const Pending& p) { return t < p.t_ns; });
  pending_.insert(at, Pending{t_ns, stream, kind, bytes_});
}

void AdcImuEncoder::flush(std::int64_t up_to_ns, RecordSink& out) {
  while (!pending_.empty() && pending_.front().t_ns <= up_to_ns) {
    const Pending& p = pending_.front();
    out.record(RawRecord{p.stream, p.kind, p.t_ns, p.bytes.data(), p.bytes.size()});
    pending_.pop_front();
  }
}

}  // namespace navd::drv

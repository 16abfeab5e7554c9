#include "drivers/imu/adc_imu_decoder.h"

#include <algorithm>

#include <cmath>
#include <cstdlib>

namespace navd::drv {
namespace {

constexpr std::uint32_t kCanEff = 0x80000000u, kCanRtr = 0x40000000u, kCanErr = 0x20000000u;
constexpr std::uint8_t kAllFrames = (1u << adc::kCanDataFrames) - 1;

std::uint16_t le16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

}  // namespace

AdcImuDecoder::AdcImuDecoder(const AdcImuConfig& config, const ImuCalibration& cal)
    : config_(config),
      calibrator_(cal, config),
      cal_serial_(cal.serial),
      roles_(config.roles()),
      period_ns_(1e9 / config.scan_rate_hz),
      delay_ns_(1e9 * (config.scan_duration_s() + config.read_latency_s)),
      leak_(1e-6 * config.clock_leak_ppm) {
  const std::array<double, adc::kChannels> tau = config.channel_instants_s();
  skew_ = false;
  for (int k = 0; k < adc::kChannels; ++k) {
    tau_ns_[k] = 1e9 * tau[k];
    skew_ = skew_ || tau[k] > 0.0;
  }
  reading_.meta.source = Source::Imu;
  reading_.meta.stream = config.card_stream;
  device_warning_.reserve(256);
}

void AdcImuDecoder::feed(const RawRecord& r, SampleSink& out) {
  if (config_.use_data_ready && r.stream == config_.data_ready_stream) {
    if (const auto e = as_gpio(r)) {
      if (e->rising) feed_edge(r.t_ns);
    } else {
      ++n_.bad_records;
    }
    return;
  }
  if (r.stream != config_.card_stream) return;
  if (const auto b = as_modbus(r)) {
    feed_modbus(*b, r.t_ns, out);
  } else if (const auto f = as_can(r)) {
    feed_can(*f, r.t_ns, out);
  } else {
    ++n_.bad_records;
  }
}

void AdcImuDecoder::mark_stale(std::int64_t) {
  ++n_.stale_marks;
  stale_pending_ = true;
  if (can_active_) ++n_.incomplete_can_scans;
  can_active_ = false;
}

void AdcImuDecoder::feed_modbus(const ModbusBlock& b, std::int64_t t_ns, SampleSink& out) {
  const std::size_t a = b.address, end = a + b.count;
  const std::size_t ring_end = adc::kRingRegister + adc::kSlotRegisters * config_.ring_size;
  const bool has_serial = a <= adc::kSerialRegister && end >= adc::kSerialRegister + 2;
  const bool has_ring = a <= adc::kNewestRegister && end >= ring_end;
  if (b.function != 4 || (!has_serial && !has_ring)) {
    ++n_.bad_records;
    return;
  }
  if (has_serial)
    report_serial(static_cast<std::uint32_t>(b.reg(adc::kSerialRegister - a)) << 16 |
                  b.reg(adc::kSerialRegister + 1 - a));
  if (!has_ring) return;

  const std::uint16_t c_new = b.reg(adc::kNewestRegister - a);
  const std::int64_t u_new = unwrap(c_new, t_ns);
  // The ring's new scans, sorted by counter (at most K: insertion sort).
  std::array<std::int64_t, adc::kMaxRing> u{};
  std::array<std::size_t, adc::kMaxRing> slot{};
  int n = 0;
  for (int j = 0; j < config_.ring_size; ++j) {
    const std::size_t base = adc::kRingRegister + adc::kSlotRegisters * j - a;
    const std::uint16_t c = b.reg(base);
    const std::uint16_t age = static_cast<std::uint16_t>(c_new - c);
    if (age >= config_.ring_size) continue;  // not yet written since power-up
    const std::int64_t uj = u_new - age;
    if (have_last_ && uj <= last_) {
      ++n_.reread_slots;  // the ring holds K scans: reading it again shows old ones
      continue;
    }
    if (std::find(u.begin(), u.begin() + n, uj) != u.begin() + n) {
      ++n_.bad_slots;  // one scan in two slots: the card's ring is inconsistent
      continue;
    }
    int k = n++;
    for (; k > 0 && u[k - 1] > uj; --k) u[k] = u[k - 1], slot[k] = slot[k - 1];
    u[k] = uj;
    slot[k] = base;
  }
  // A read that brings no new scan is a duplicate: the card was polled faster
  // than it scans, or the reply was repeated.
  if (n == 0 && have_last_) ++n_.duplicates;
  for (int k = 0; k < n; ++k) observe_clock(u[k], t_ns);
  Counts counts;
  for (int k = 0; k < n; ++k) {
    for (int ch = 0; ch < adc::kChannels; ++ch) counts[ch] = b.reg(slot[k] + 1 + ch);
    hand_on(u[k], counts, t_ns, out);
  }
}

void AdcImuDecoder::feed_can(const CanFrame& f, std::int64_t t_ns, SampleSink& out) {
  if (f.can_id & kCanErr) {
    ++n_.bad_records;
    return;
  }
  const std::uint32_t id = f.can_id & 0x7FF;
  if (f.can_id & (kCanEff | kCanRtr) || id < config_.can_base_id ||
      (id >= config_.can_base_id + adc::kCanDataFrames &&
       id != config_.can_base_id + adc::kCanIdFrameOffset)) {
    ++n_.foreign_can_frames;
    return;
  }
  if (id == config_.can_base_id + adc::kCanIdFrameOffset) {
    if (f.length < 4) {
      ++n_.bad_records;
      return;
    }
    report_serial(static_cast<std::uint32_t>(le16(f.data)) |
                  static_cast<std::uint32_t>(le16(f.data + 2)) << 16);
    return;
  }
  if (f.length != 8) {
    ++n_.bad_records;
    return;
  }
  const int i = static_cast<int>(id - config_.can_base_id);
  const std::uint16_t c = le16(f.data);
  if (can_active_ && c != can_counter_) {
    ++n_.incomplete_can_scans;
    can_active_ = false;
  }
  if (!can_active_) {
    can_active_ = true;
    can_counter_ = c;
    can_mask_ = 0;
  }
  if (can_mask_ & (1u << i)) {
    ++n_.duplicate_can_frames;
    return;
  }
  can_mask_ |= static_cast<std::uint8_t>(1u << i);
  for (int k = 0; k < adc::kCanChannelsPerFrame; ++k) {
    const int ch = adc::kCanChannelsPerFrame * i + k;
    if (ch < adc::kChannels) can_counts_[ch] = le16(f.data + 2 + 2 * k);
  }
  if (can_mask_ != kAllFrames) return;
  can_active_ = false;
  const std::int64_t u = unwrap(c, t_ns);
  if (have_last_ && u <= last_) {
    ++n_.duplicates;
    return;
  }
  observe_clock(u, t_ns);
  hand_on(u, can_counts_, t_ns, out);
}

void AdcImuDecoder::feed_edge(std::int64_t t_ns) {
  if (edge_count_ > 0 && t_ns < edges_[(edge_count_ - 1) % kEdgeRing]) edges_in_order_ = false;
  edges_[edge_count_ % kEdgeRing] = t_ns;
  ++edge_count_;
  ++n_.edges;
}

void AdcImuDecoder::report_serial(std::uint32_t serial) {
  device_serial_ = serial;
  if (serial == cal_serial_) {
    device_check_ = DeviceCheck::Match;
    return;
  }
  ++n_.device_id_mismatches;
  if (device_check_ == DeviceCheck::Mismatch) return;
  device_check_ = DeviceCheck::Mismatch;
  device_warning_ = "IMU ADC card reports serial " + std::to_string(serial) +
                    " but its calibration file is for serial " + std::to_string(cal_serial_) +
                    (config_.strict_device_id
                         ? ": scans refused (strict_device_id)"
                         : ": decoding with a calibration of another device "
                           "(set strict_device_id to refuse)");
}

std::int64_t AdcImuDecoder::unwrap(std::uint16_t c, std::int64_t t_ns) {
  if (have_last_) {
    const double elapsed = static_cast<double>(t_ns - last_arrival_ns_) / period_ns_;
    const std::int64_t expected = last_ + std::max<std::int64_t>(0, std::llround(elapsed));
    const std::int64_t u =
        expected + static_cast<std::int16_t>(static_cast<std::uint16_t>(c - expected));
    if (!restarted(u)) return u;
  }
  return c;
}

bool AdcImuDecoder::restarted(std::int64_t u) {
  if (u >= last_ - config_.ring_size) return false;
  ++n_.restarts;
  have_last_ = have_t0_ = have_prev_ = false;
  stale_pending_ = true;
  return true;
}

void AdcImuDecoder::observe_clock(std::int64_t u, std::int64_t t_arrival_ns) {
  const std::int64_t candidate =
      t_arrival_ns - std::llround(delay_ns_ + static_cast<double>(u) * period_ns_);
  if (!have_t0_) {
    have_t0_ = true;
    t0_ns_ = candidate;
  } else {
    const std::int64_t leaked =
        t0_ns_ + std::llround(leak_ * static_cast<double>(t_arrival_ns - t_observed_ns_));
    t0_ns_ = std::min(leaked, candidate);
  }
  t_observed_ns_ = t_arrival_ns;
}

std::int64_t AdcImuDecoder::scan_time(std::int64_t u) {
  const std::int64_t model = t0_ns_ + std::llround(static_cast<double>(u) * period_ns_);
  if (!config_.use_data_ready) return model;
  std::int64_t best = 0, best_d = std::llround(0.5 * period_ns_);
  bool found = false;
  const std::uint64_t n = std::min<std::uint64_t>(edge_count_, kEdgeRing);
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::int64_t e = edges_[(edge_count_ - 1 - k) % kEdgeRing];
    // Newest first: with the edges in order, every one older than this is
    // further before the model or already used, and cannot pair better.
    if (edges_in_order_ && (e <= last_edge_used_ns_ || model - e >= best_d)) break;
    const std::int64_t d = std::llabs(e - model);
    if (e > last_edge_used_ns_ && d < best_d) best = e, best_d = d, found = true;
  }
  if (!found) {
    ++n_.edges_unpaired;
    return model;
  }
  last_edge_used_ns_ = best;
  return best;
}

void AdcImuDecoder::hand_on(std::int64_t u, const Counts& counts, std::int64_t t_arrival_ns,
                            SampleSink& out) {
  if (have_last_ && u > last_ + 1) {
    n_.missed += static_cast<std::uint64_t>(u - last_ - 1);
    stale_pending_ = true;
  }
  have_last_ = true;
  last_ = u;
  last_arrival_ns_ = t_arrival_ns;
  if (config_.strict_device_id && device_check_ != DeviceCheck::Match) {
    ++n_.refused_scans;
    have_prev_ = false;
    return;
  }
  std::array<double, adc::kChannels> vm, v;
  bool saturated = false;
  for (int ch = 0; ch < adc::kChannels; ++ch) {
    vm[ch] = adc::counts_to_volts(counts[ch], config_.full_scale_V);
    saturated = saturated || (roles_[ch] != ChannelRole::Spare && adc::at_rail(counts[ch]));
  }
  calibrator_.remove_charge_injection(vm, v);

  std::int64_t t = scan_time(u);
  if (seq_ > 0 && t <= last_valid_ns_) {
    ++n_.time_clamped;
    t = last_valid_ns_ + 1;
  }
  std::uint32_t flags = 0;
  std::array<double, adc::kChannels> vi = v;
  if (have_prev_ && prev_u_ == u - 1 && skew_) {
    // Consecutive scans are one card period apart whatever the host clock
    // model says (a clamped or jittered scan time must not scale the step).
    for (int ch = 0; ch < adc::kChannels; ++ch)
      vi[ch] -= (v[ch] - prev_v_[ch]) * tau_ns_[ch] / period_ns_;
    flags |= kInterpolated;
    if (prev_saturated_) flags |= kSaturated;
  }
  if (saturated) flags |= kSaturated;
  if (flags & kSaturated) ++n_.saturated;
  if (stale_pending_) flags |= kStale;
  stale_pending_ = false;

  have_prev_ = true;
  prev_u_ = u;
  prev_v_ = v;
  prev_saturated_ = saturated;
  last_valid_ns_ = t;

  calibrator_.to_physical(vi, reading_.payload);
  reading_.payload.t_ns = t;
  reading_.meta.seq = seq_++;
  reading_.meta.t_valid_ns = t;
  reading_.meta.t_arrival_ns = t_arrival_ns;
  reading_.meta.flags = flags;
  ++n_.scans;
  out.imu(reading_);
}

void AdcImuDecoder::visit_counters(const CounterVisitor& v) const {
  v("scans", n_.scans);
  v("duplicates", n_.duplicates);
  v("reread_slots", n_.reread_slots);
  v("missed", n_.missed);
  v("restarts", n_.restarts);
  v("bad_records", n_.bad_records);
  v("bad_slots", n_.bad_slots);
  v("incomplete_can_scans", n_.incomplete_can_scans);
  v("duplicate_can_frames", n_.duplicate_can_frames);
  v("foreign_can_frames", n_.foreign_can_frames);
  v("saturated", n_.saturated);
  v("edges", n_.edges);
  v("edges_unpaired", n_.edges_unpaired);
  v("device_id_mismatches", n_.device_id_mismatches);
  v("refused_scans", n_.refused_scans);
  v("stale_marks", n_.stale_marks);
  v("time_clamped", n_.time_clamped);
}

}  // namespace navd::drv

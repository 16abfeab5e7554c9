// The ADC card's decoder: Modbus ring reads or CAN frames of the card stream,
// and the data-ready line's edges, to ImuReadings (rates, m/s^2 and rad/s, with
// the accelerometer temperatures) aligned to the scan start. docs/drivers_imu.md.
//
// Scan counter: 16 bits, unwrapped against the arrival time (expected counter
// = last + elapsed * scan rate), so wraps and long outages are followed. Every
// scan is handed on once, in counter order; scans seen again are duplicates,
// counter gaps are missed scans (the next sample is kStale); a counter more
// than K scans behind the last one handed on is a card restart (tracking and
// the clock model start again).
//
// Scan time, without the data-ready line: t_n = t0 + n / scan_rate, with t0 the
// min-filtered offset min_n(t_arrival,n - D - n / scan_rate), D = the scan's
// conversion time + read_latency_s (a scan cannot arrive before it was taken),
// allowed to rise by clock_leak_ppm of the elapsed time so that a card clock
// slower than the host's is followed. With the line: the rising edge nearest
// the model time (within half a scan period, after the edge used last): edges
// are paired to scans by order, the model only picks which edge is first.
//
// Alignment: channel k of scan n is converted at t_n + tau_k. The sample at t_n
// interpolates each channel linearly between scans n-1 and n (in volts after
// the charge-injection correction, before the polynomials, which need the
// three axes at one instant) and carries kInterpolated. The first scan after a
// gap has no predecessor: it is handed on with the channels at their own
// instants (skew up to scan_duration_s()), without the flag.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "drivers/decoder.h"
#include "drivers/imu/adc_config.h"
#include "drivers/imu/calibration.h"

namespace navd::drv {

class AdcImuDecoder : public Decoder {
 public:
  enum class DeviceCheck { Unknown, Match, Mismatch };

  /// Throws std::invalid_argument when the config is invalid or the
  /// calibration does not fit it (ImuCalibrator).
  AdcImuDecoder(const AdcImuConfig& config, const ImuCalibration& cal);

  void feed(const RawRecord& r, SampleSink& out) override;
  void mark_stale(std::int64_t t_ns) override;
  void visit_counters(const CounterVisitor& v) const override;

  /// The device's serial against the calibration's. In strict_device_id mode
  /// scans are refused (counted) until a matching serial has been read.
  DeviceCheck device_check() const { return device_check_; }
  std::uint32_t device_serial() const { return device_serial_; }
  /// The loud warning of a mismatch for the caller to log ("" while none).
  const std::string& device_warning() const { return device_warning_; }

 private:
  using Counts = std::array<std::uint16_t, adc::kChannels>;
  struct Counters {
    std::uint64_t scans = 0, duplicates = 0, reread_slots = 0, missed = 0, restarts = 0, bad_records = 0,
                  bad_slots = 0, incomplete_can_scans = 0, duplicate_can_frames = 0,
                  foreign_can_frames = 0, saturated = 0, edges = 0, edges_unpaired = 0,
                  device_id_mismatches = 0, refused_scans = 0, stale_marks = 0,
                  time_clamped = 0;
  };
  static constexpr int kEdgeRing = 64;

  void feed_modbus(const ModbusBlock& b, std::int64_t t_ns, SampleSink& out);
  void feed_can(const CanFrame& f, std::int64_t t_ns, SampleSink& out);
  void feed_edge(std::int64_t t_ns);
  void report_serial(std::uint32_t serial);
  /// The unwrapped counter of c arriving at t_ns; on a card restart the
  /// tracking starts again from c.
  std::int64_t unwrap(std::uint16_t c, std::int64_t t_ns);
  bool restarted(std::int64_t u);
  void observe_clock(std::int64_t u, std::int64_t t_arrival_ns);
  std::int64_t scan_time(std::int64_t u);
  void hand_on(std::int64_t u, const Counts& counts, std::int64_t t_arrival_ns, SampleSink& out);

  AdcImuConfig config_;
  ImuCalibrator calibrator_;
  std::uint32_t cal_serial_;
  std::array<ChannelRole, adc::kChannels> roles_;
  std::array<double, adc::kChannels> tau_ns_;
  double period_ns_, delay_ns_, leak_;
  bool skew_;

  Counters n_;
  DeviceCheck device_check_ = DeviceCheck::Unknown;
  std::uint32_t device_serial_ = 0;
  std::string device_warning_;

  bool have_last_ = false;
  std::int64_t last_ = 0, last_arrival_ns_ = 0;
  bool stale_pending_ = false;

  bool have_t0_ = false;
  std::int64_t t0_ns_ = 0, t_observed_ns_ = 0;

  std::array<std::int64_t, kEdgeRing> edges_{};
  std::uint64_t edge_count_ = 0;
  bool edges_in_order_ = true;  // every edge so far after the one before it
  std::int64_t last_edge_used_ns_ = INT64_MIN;  // none yet: an edge at any time pairs

  bool have_prev_ = false;
  std::int64_t prev_u_ = 0, last_valid_ns_ = 0;
  bool prev_saturated_ = false;
  std::array<double, adc::kChannels> prev_v_{};

  bool can_active_ = false;
  std::uint16_t can_counter_ = 0;
  std::uint8_t can_mask_ = 0;
  Counts can_counts_{};

  ImuReading reading_;
  std::uint64_t seq_ = 0;
};

}  // namespace navd::drv

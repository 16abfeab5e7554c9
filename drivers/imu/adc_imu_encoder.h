// The ADC card as the simulator needs it: physical IMU samples in, the card's
// records out (Modbus ring reads or CAN frames, data-ready edges), through the
// inverse of the decoder's chain: thermal bias added, polynomials inverted by
// Newton iteration, charge injection applied forward in scan order, each
// channel taken at its own conversion instant, quantised to counts and
// clipped at the rails.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "drivers/imu/adc_config.h"
#include "drivers/imu/calibration.h"
#include "drivers/raw_record.h"

namespace navd::drv {

struct AdcEncoderOptions {
  enum class Transport { Modbus, Can };
  Transport transport = Transport::Modbus;
  int scans_per_read = 1;  // Modbus: one ring read (registers 2 .. 2 + 17 K) every this many scans
  /// From the newest scan's last conversion to its record's time.
  double read_latency_s = 0.5e-3;
  double can_frame_period_s = 0.13e-3;  // between a scan's 6 frames (1 Mbit/s: ~0.13 ms)
  double can_id_period_s = 1.0;         // the serial frame, first before the first scan
  std::uint16_t first_counter = 0;
  std::uint8_t unit = 1;  // Modbus unit id
  std::uint32_t data_ready_line = 0;
  std::optional<std::uint32_t> serial;  // the card's serial; default: the calibration's
};

class AdcImuEncoder {
 public:
  /// Throws std::invalid_argument on an invalid config, calibration or options.
  AdcImuEncoder(const AdcImuConfig& config, const ImuCalibration& cal,
                const AdcEncoderOptions& options = {});

  /// Counts of the scan starting at s0.t_ns: channel k is the sample
  /// interpolated linearly between s0 and s1 (s1.t_ns > s0.t_ns) at its own
  /// conversion instant. False when a polynomial cannot reach the sample
  /// (that triad's counts are then clipped at a rail).
  bool scan_counts(const ImuSample& s0, const ImuSample& s1,
                   std::array<std::uint16_t, adc::kChannels>& counts) const;

  /// Takes the next sample (samples are the scan starts: at the scan rate, in
  /// rates) and writes the records that are due, in time order. Scan n is
  /// encoded once sample n+1 is known.
  void push(const ImuSample& s, RecordSink& out);
  /// Encodes the last scan (its later channels extrapolated linearly from the
  /// last two samples) and writes every record still due.
  void finish(RecordSink& out);

  std::uint64_t scans() const { return scans_; }
  std::uint64_t unreachable_scans() const { return unreachable_; }

  /// The 6 data frames of a scan (docs/drivers_imu.md).
  static void can_frames(std::uint16_t counter, const std::array<std::uint16_t, adc::kChannels>& c,
                         std::array<std::array<std::uint8_t, 8>, adc::kCanDataFrames>& frames);

 private:
  struct Pending {
    std::int64_t t_ns;
    std::uint16_t stream;
    RecordKind kind;
    std::vector<std::uint8_t> bytes;
  };
  void encode_scan(const ImuSample& s0, const ImuSample& s1, RecordSink& out);
  void queue(std::int64_t t_ns, std::uint16_t stream, RecordKind kind);
  void flush(std::int64_t up_to_ns, RecordSink& out);
  void queue_serial(std::int64_t t_ns);

  AdcImuConfig config_;
  AdcEncoderOptions options_;
  ImuCalibrator calibrator_;
  std::uint32_t serial_;
  std::array<double, adc::kChannels> tau_s_;
  std::int64_t delay_ns_;
  std::vector<std::uint16_t> image_;  // input registers 0 .. 2 + 17 K
  std::deque<Pending> pending_;
  std::vector<std::uint8_t> bytes_;
  std::optional<ImuSample> before_, prev_;
  std::uint16_t counter_;
  std::uint64_t scans_ = 0, unreachable_ = 0;
  std::int64_t next_id_ns_ = 0;
};

}  // namespace navd::drv

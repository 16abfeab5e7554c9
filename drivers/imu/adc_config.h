// The ADC card's configuration: which channel carries which sensor, the scan
// order and timing, the converter scaling, the transports' ids, and the
// calibration choices. Defaults are the simulator's card (docs/drivers_imu.md).
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "drivers/imu/adc_card.h"

namespace navd::drv {

/// Equations 2 and 3 of Lorga et al. (the off-line calibration), or the
/// manufacturer's scale and bias only (for comparison, as in the paper's figs. 3-4).
enum class CalibrationModel { Paper, Manufacturer };

/// What a channel carries; axes x, y, z in that order within each group.
enum class ChannelRole : std::uint8_t {
  GyroX, GyroY, GyroZ, AccelX, AccelY, AccelZ,
  AccelTempX, AccelTempY, AccelTempZ, GyroTempX, GyroTempY, GyroTempZ, Spare
};

struct AdcImuConfig {
  static constexpr int kNone = -1;  // sensor not connected
  // Channel numbers 0..15; temperatures may be kNone. Unlisted channels are spare.
  std::array<int, 3> gyro_channel{0, 1, 2};
  std::array<int, 3> accel_channel{3, 4, 5};
  std::array<int, 3> accel_temp_channel{6, 7, 8};
  std::array<int, 3> gyro_temp_channel{9, 10, 11};
  /// The order the multiplexer converts the channels in: a permutation of 0..15.
  std::array<int, adc::kChannels> scan_order{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  double scan_rate_hz = 200.0;
  double full_scale_V = 10.0;
  /// The k-th channel in scan order is converted at scan start + offset + k * period.
  double channel_period_s = 20e-6;
  double scan_start_offset_s = 0.0;
  int ring_size = 7;  // K, 1..7
  std::uint32_t can_base_id = 0x100;  // 11-bit
  std::uint16_t card_stream = 0;
  std::uint16_t data_ready_stream = 3;
  bool use_data_ready = false;
  bool strict_device_id = false;
  CalibrationModel model = CalibrationModel::Paper;
  /// True when the filter carries the accelerometer temperature states: it then
  /// applies the accelerometer thermal model itself and the decoder must not.
  bool thermal_in_filter = false;
  /// Timing model (no data-ready line, and edge pairing): the least delay from a
  /// scan's last conversion to its record's arrival that the transport always
  /// has (e.g. a Modbus RTU reply's transmission time). 0 for TCP and CAN.
  double read_latency_s = 0.0;
  /// How fast the min-filtered clock offset may rise (card clock slower than
  /// the host's): bounds the card's clock error it can follow.
  double clock_leak_ppm = 200.0;

  /// Throws std::invalid_argument naming the key and why (e.g. a channel used twice).
  void validate() const;

  /// Role of each channel (Spare for unlisted ones). Requires a valid config.
  std::array<ChannelRole, adc::kChannels> roles() const;
  /// Conversion instant of each channel after the scan start (s).
  std::array<double, adc::kChannels> channel_instants_s() const;
  /// From scan start to the last conversion's end (s).
  double scan_duration_s() const;
};

/// "accel_temp_channel" etc.: the config key of a role's channel array.
const char* role_key(ChannelRole r);

}  // namespace navd::drv

#include "drivers/imu/adc_config.h"

#include <cmath>

namespace navd::drv {
namespace {

constexpr const char* kAxis[3] = {"x", "y", "z"};

void require(bool ok, const std::string& key, const std::string& why) {
  if (!ok) throw std::invalid_argument("IMU ADC config: " + key + ": " + why);
}

struct Group {
  const std::array<int, 3>* channels;
  ChannelRole first;
  bool optional;
};

std::array<Group, 4> groups(const AdcImuConfig& c) {
  return {{{&c.gyro_channel, ChannelRole::GyroX, false},
           {&c.accel_channel, ChannelRole::AccelX, false},
           {&c.accel_temp_channel, ChannelRole::AccelTempX, true},
           {&c.gyro_temp_channel, ChannelRole::GyroTempX, true}}};
}

}  // namespace

const char* role_key(ChannelRole r) {
  switch (r) {
    case ChannelRole::GyroX: case ChannelRole::GyroY: case ChannelRole::GyroZ:
      return "gyro_channel";
    case ChannelRole::AccelX: case ChannelRole::AccelY: case ChannelRole::AccelZ:
      return "accel_channel";
    case ChannelRole::AccelTempX: case ChannelRole::AccelTempY: case ChannelRole::AccelTempZ:
      return "accel_temp_channel";
    case ChannelRole::GyroTempX: case ChannelRole::GyroTempY: case ChannelRole::GyroTempZ:
      return "gyro_temp_channel";
    case ChannelRole::Spare: break;
  }
  return "spare";
}

void AdcImuConfig::validate() const {
  std::array<std::string, adc::kChannels> user;
  for (const Group& g : groups(*this)) {
    for (int a = 0; a < 3; ++a) {
      const int ch = (*g.channels)[a];
      const std::string key = std::string(role_key(g.first)) + "[" + kAxis[a] + "]";
      if (ch == kNone && g.optional) continue;
      require(ch >= 0 && ch < adc::kChannels, key,
              "channel " + std::to_string(ch) + " is not 0..15" +
                  (g.optional ? " (or -1: not connected)" : ""));
      require(user[ch].empty(), key,
              "channel " + std::to_string(ch) + " is already used by " + user[ch]);
      user[ch] = key;
    }
  }
  std::array<bool, adc::kChannels> seen{};
  for (int k = 0; k < adc::kChannels; ++k) {
    const int ch = scan_order[k];
    require(ch >= 0 && ch < adc::kChannels, "scan_order",
            "entry " + std::to_string(k) + " is " + std::to_string(ch) + ", not a channel 0..15");
    require(!seen[ch], "scan_order", "channel " + std::to_string(ch) + " appears twice");
    seen[ch] = true;
  }
  require(std::isfinite(scan_rate_hz) && scan_rate_hz > 0, "scan_rate_hz", "must be > 0");
  require(std::isfinite(full_scale_V) && full_scale_V > 0, "full_scale_V", "must be > 0");
  require(std::isfinite(channel_period_s) && channel_period_s >= 0, "channel_period_s",
          "must be >= 0");
  require(std::isfinite(scan_start_offset_s) && scan_start_offset_s >= 0, "scan_start_offset_s",
          "must be >= 0");
  require(scan_duration_s() < 1.0 / scan_rate_hz, "channel_period_s",
          "scan_start_offset_s + 16 * channel_period_s = " + std::to_string(scan_duration_s()) +
              " s does not fit in one scan period (" + std::to_string(1.0 / scan_rate_hz) + " s)");
  require(ring_size >= 1 && ring_size <= adc::kMaxRing, "ring_size",
          "must be 1..7 (one Modbus read of 1 + 17 K registers, at most 125)");
  require(can_base_id + adc::kCanIdFrameOffset <= 0x7FF, "can_base_id",
          "base + 0x10 must be an 11-bit id (<= 0x7FF)");
  require(!use_data_ready || data_ready_stream != card_stream, "data_ready_stream",
          "must differ from card_stream");
  require(std::isfinite(read_latency_s) && read_latency_s >= 0, "read_latency_s", "must be >= 0");
  require(std::isfinite(clock_leak_ppm) && clock_leak_ppm >= 0, "clock_leak_ppm", "must be >= 0");
}

std::array<ChannelRole, adc::kChannels> AdcImuConfig::roles() const {
  std::array<ChannelRole, adc::kChannels> r;
  r.fill(ChannelRole::Spare);
  for (const Group& g : groups(*this))
    for (int a = 0; a < 3; ++a)
      if ((*g.channels)[a] != kNone)
        r[(*g.channels)[a]] = static_cast<ChannelRole>(static_cast<int>(g.first) + a);
  return r;
}

std::array<double, adc::kChannels> AdcImuConfig::channel_instants_s() const {
  std::array<double, adc::kChannels> t{};
  for (int k = 0; k < adc::kChannels; ++k)
    t[scan_order[k]] = scan_start_offset_s + k * channel_period_s;
  return t;
}

double AdcImuConfig::scan_duration_s() const {
  return scan_start_offset_s + adc::kChannels * channel_period_s;
}

}  // namespace navd::drv

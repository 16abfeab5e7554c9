// What a fluxgate magnetometer decoder is told at construction: which
// transport carries the sensor, on which stream, the frame / register / CAN
// layout, the scaling to nT and the latency. The frame formats themselves are
// defined in docs/drivers_mag.md. The decoders hand on the field in the
// magnetometer's own axes; mounting rotation and hard/soft-iron calibration
// are the filter's ([mag] in docs/config.md), never applied here.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace navd::drv {

enum class MagTransport { Serial, Modbus, Can };
enum class MagAdcCoding { TwosComplement, OffsetBinary };

/// The serial digital fluxgate's line ($MAGXYZ frames). The line settings
/// themselves (parity, flow control) are the termios transport's; the decoder
/// needs the character time to back-date a frame's first byte within a read.
struct MagSerialLayout {
  int baud = 115200;
  int bits_per_char = 10;  // start + data + parity + stop: 10 for 8N1, 11 for 8E1 or 8N2
};

/// An analog fluxgate digitized by a Modbus ADC module (input registers).
struct MagModbusLayout {
  int unit = 1;
  int first_register = 0;  // the X channel; Y, Z (and temperature) follow
  int channels = 3;        // 3: X Y Z; 4: X Y Z temperature
  MagAdcCoding coding = MagAdcCoding::TwosComplement;
  double full_scale_V = 10.0;  // volts = counts * full_scale_V / 32768
  // nT = scale_nT_per_V * volts + offset_nT, per axis: the sensor's data sheet
  // (a +-10 V, +-100 uT fluxgate: 10000 nT/V), not the vehicle's iron.
  Eigen::Vector3d scale_nT_per_V = Eigen::Vector3d::Constant(10000.0);
  Eigen::Vector3d offset_nT = Eigen::Vector3d::Zero();
  // The fourth channel: degC = temperature_C_per_V * volts + temperature_offset_C
  // (the sensor's temperature output; 100 degC/V is 10 mV/degC).
  double temperature_C_per_V = 100.0;
  double temperature_offset_C = 0.0;
  double poll_rate_hz = 20.0;  // the module has no buffer: one block per poll
};

/// Two classic CAN frames per sample at base_id and base_id + 1.
struct MagCanLayout {
  std::uint32_t base_id = 0x310;
  bool extended = false;  // 29-bit identifiers
};

struct MagDecoderConfig {
  MagTransport transport = MagTransport::Serial;
  std::uint16_t stream = 2;  // RawRecord::stream of the sensor's records
  // Measurement instant to the reference event (first byte of a serial frame,
  // arrival of a Modbus reply or of the first CAN frame): filter group delay,
  // conversion, the module's turnaround. Subtracted to give the time of validity.
  std::int64_t latency_ns = 0;
  // Serial and CAN: a component at or beyond +-range_nT is flagged saturated
  // (Modbus modules are flagged at the converter's rails instead).
  double range_nT = 100000.0;
  MagSerialLayout serial;
  MagModbusLayout modbus;
  MagCanLayout can;
};

/// A config the user must fix: what() is "KEY: why", KEY the config key under
/// [mag.device] (docs/drivers_mag.md), e.g. "mag.device.modbus.channels".
class MagConfigError : public std::runtime_error {
 public:
  MagConfigError(const std::string& key, const std::string& why);
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// Throws MagConfigError for the first invalid member of the selected
/// transport's layout (and of the shared members).
void validate(const MagDecoderConfig& c);

/// The config file's names: "serial", "modbus", "can" (key mag.device.transport)
/// and "twos_complement", "offset_binary" (key mag.device.modbus.coding);
/// another name throws MagConfigError naming the key and the accepted names.
MagTransport parse_transport(const std::string& name);
MagAdcCoding parse_coding(const std::string& name);

}  // namespace navd::drv

#include "drivers/mag/mag_config.h"

#include <cmath>

namespace navd::drv {
namespace {

constexpr std::uint32_t kStdIdMax = 0x7FF, kExtIdMax = 0x1FFFFFFF;

void require(bool ok, const char* key, const std::string& why) {
  if (!ok) throw MagConfigError(std::string("mag.device.") + key, why);
}

void validate_serial(const MagSerialLayout& s) {
  require(s.baud >= 300 && s.baud <= 4000000, "serial.baud",
          "must be the line's baud rate, 300 .. 4000000, got " + std::to_string(s.baud));
  require(s.bits_per_char >= 7 && s.bits_per_char <= 12, "serial.bits_per_char",
          "must count start, data, parity and stop bits (10 for 8N1), got " +
              std::to_string(s.bits_per_char));
}

void validate_modbus(const MagModbusLayout& m) {
  require(m.unit >= 1 && m.unit <= 255, "modbus.unit",
          "must be the module's unit id 1 .. 255 (0 is broadcast: no reply), got " +
              std::to_string(m.unit));
  require(m.channels == 3 || m.channels == 4, "modbus.channels",
          "must be 3 (X Y Z) or 4 (X Y Z temperature), got " + std::to_string(m.channels));
  require(
      m.first_register >= 0 && m.first_register + m.channels <= 65536, "modbus.first_register",
      "the block must lie within registers 0 .. 65535, got " + std::to_string(m.first_register));
  require(std::isfinite(m.full_scale_V) && m.full_scale_V > 0, "modbus.full_scale_V",
          "must be the converter's positive full scale in volts");
  for (int i = 0; i < 3; ++i) {
    require(std::isfinite(m.scale_nT_per_V[i]) && m.scale_nT_per_V[i] != 0, "modbus.scale_nT_per_V",
            "each axis needs a finite, non-zero scale (nT per volt)");
    require(std::isfinite(m.offset_nT[i]), "modbus.offset_nT", "each axis needs a finite offset");
  }
  require(std::isfinite(m.poll_rate_hz) && m.poll_rate_hz > 0 && m.poll_rate_hz <= 1000,
          "modbus.poll_rate_hz", "must be in (0, 1000] Hz");
}

void validate_can(const MagCanLayout& c) {
  const std::uint32_t max = c.extended ? kExtIdMax : kStdIdMax;
  require(c.base_id < max, "can.base_id",
          std::string("base_id and base_id + 1 must be ") +
              (c.extended ? "29-bit identifiers (<= 0x1FFFFFFE)"
                          : "11-bit identifiers (<= 0x7FE); set can.extended for 29-bit ids"));
}

}  // namespace

MagConfigError::MagConfigError(const std::string& key, const std::string& why)
    : std::runtime_error(key + ": " + why), key_(key) {}

void validate(const MagDecoderConfig& c) {
  require(c.latency_ns >= 0 && c.latency_ns <= 1000000000, "latency_ms",
          "must be in [0, 1000] ms: the delay from the measurement to the reference event");
  require(std::isfinite(c.range_nT) && c.range_nT > 0, "range_nT",
          "must be the sensor's positive full-scale range in nT");
  switch (c.transport) {
    case MagTransport::Serial: validate_serial(c.serial); break;
    case MagTransport::Modbus: validate_modbus(c.modbus); break;
    case MagTransport::Can: validate_can(c.can); break;
  }
}

MagTransport parse_transport(const std::string& name) {
  if (name == "serial") return MagTransport::Serial;
  if (name == "modbus") return MagTransport::Modbus;
  if (name == "can") return MagTransport::Can;
  throw MagConfigError("mag.device.transport",
                       "\"" + name + "\" is not one of \"serial\", \"modbus\", \"can\"");
}

MagAdcCoding parse_coding(const std::string& name) {
  if (name == "twos_complement") return MagAdcCoding::TwosComplement;
  if (name == "offset_binary") return MagAdcCoding::OffsetBinary;
  throw MagConfigError("mag.device.modbus.coding",
                       "\"" + name + "\" is not one of \"twos_complement\", \"offset_binary\"");
}

}  // namespace navd::drv

#include "config/device_checks.h"

#include <stdexcept>

#include "config/thermal_rule.h"

namespace navd::config_detail {
namespace {

const char* link_name(LinkKind k) {
  switch (k) {
    case LinkKind::None: return "none";
    case LinkKind::Serial: return "serial";
    case LinkKind::ModbusRtu: return "modbus_rtu";
    case LinkKind::ModbusTcp: return "modbus_tcp";
    case LinkKind::Can: return "can";
  }
  return "?";
}

bool carries(LinkKind link, drv::MagTransport frames) {
  switch (link) {
    case LinkKind::None: return true;
    case LinkKind::Serial: return frames == drv::MagTransport::Serial;
    case LinkKind::ModbusRtu:
    case LinkKind::ModbusTcp: return frames == drv::MagTransport::Modbus;
    case LinkKind::Can: return frames == drv::MagTransport::Can;
  }
  return false;
}

using LineOf = std::function<int(const std::string&)>;

void require_link(const std::string& file, const LineOf& line_of, const char* section, LinkKind k,
                  bool ok, const char* allowed) {
  const std::string key = std::string(section) + ".link";
  if (!ok)
    throw ConfigError(file, line_of(key), key,
                      std::string("\"") + link_name(k) + "\" cannot reach this device; use " +
                          allowed);
}

// The drivers' own checks name their member; the error is put at the
// section's header.
template <class F>
void checked(const std::string& file, const LineOf& line_of, const char* section, F&& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(file, line_of(section), section, e.what());
  } catch (const drv::MagConfigError& e) {
    throw ConfigError(file, line_of(e.key()), e.key(), e.what());
  }
}

int bits_per_char(const drv::SerialLine& l) {
  return 1 + l.data_bits + (l.parity == drv::Parity::None ? 0 : 1) + l.stop_bits;
}

}  // namespace

}  // namespace navd::config_detail

namespace navd {

void derive_device_settings(NavdConfig& c) {
  DevicesConfig& d = c.devices;
  d.imu.use_data_ready = d.imu_data_ready.enabled;
  d.imu.thermal_in_filter = !decoder_removes_thermal_bias(c.filter);
  d.mag.serial.baud = d.mag_link.line.baud;
  d.mag.serial.bits_per_char = config_detail::bits_per_char(d.mag_link.line);
  d.mag.modbus.unit = d.mag_link.unit;
  d.mag.modbus.poll_rate_hz = d.mag_link.poll_rate_hz;
}

}  // namespace navd

namespace navd::config_detail {

void finish_devices(NavdConfig& c, const std::string& file, const LineOf& line_of) {
  derive_device_settings(c);
  const DevicesConfig& d = c.devices;

  const LinkKind imu = d.imu_link.kind, gps = d.gps_link.kind, mag = d.mag_link.kind;
  require_link(file, line_of, "imu.device", imu, imu != LinkKind::Serial,
               "none, modbus_rtu, modbus_tcp or can");
  require_link(file, line_of, "gps.device", gps, gps == LinkKind::None || gps == LinkKind::Serial,
               "none or serial");
  require_link(file, line_of, "mag.device", mag, carries(mag, d.mag.transport),
               "the link that carries its frames (serial, modbus_rtu/modbus_tcp, can) or none");
  checked(file, line_of, "imu.device", [&] { d.imu.validate(); });
  checked(file, line_of, "gps.device", [&] { drv::gps::validate(d.gps); });
  checked(file, line_of, "mag.device", [&] { drv::validate(d.mag); });
}

}  // namespace navd::config_detail

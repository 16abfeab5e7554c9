#include "daemon/links.h"

#include "core/time.h"

namespace navd::daemon {

drv::SerialConfig serial_config(const LinkConfig& l, std::uint16_t stream) {
  drv::SerialConfig c;
  c.path = l.path;
  c.line = l.line;
  c.flow = l.flow;
  c.stream = stream;
  return c;
}

drv::ModbusConfig modbus_config(const LinkConfig& l, std::uint16_t stream) {
  drv::ModbusConfig c;
  if (l.kind == LinkKind::ModbusRtu) c.link = drv::ModbusRtuLink{l.path, l.line};
  else c.link = drv::ModbusTcpLink{l.host, l.port};
  c.unit = l.unit;
  c.response_timeout_ns = s_to_ns(l.response_timeout_s);
  c.stream = stream;
  return c;
}

drv::CanConfig can_config(const LinkConfig& l, std::uint16_t stream) {
  drv::CanConfig c;
  c.interface = l.interface;
  c.stream = stream;
  return c;
}

}  // namespace navd::daemon

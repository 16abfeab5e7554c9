// A device's [*.device] link (config/devices.h) as the settings of the
// transport that reaches it.
#pragma once

#include <cstdint>

#include "config/devices.h"
#include "drivers/transport/can_socket.h"
#include "drivers/transport/modbus_client.h"
#include "drivers/transport/serial_port.h"

namespace navd::daemon {

drv::SerialConfig serial_config(const LinkConfig& l, std::uint16_t stream);
/// Modbus RTU or TCP, by l.kind.
drv::ModbusConfig modbus_config(const LinkConfig& l, std::uint16_t stream);
drv::CanConfig can_config(const LinkConfig& l, std::uint16_t stream);

}  // namespace navd::daemon

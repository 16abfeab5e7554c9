#include "drivers/mag/mag_decoder.h"

#include "drivers/mag/mag_can.h"
#include "drivers/mag/mag_modbus.h"
#include "drivers/mag/mag_serial.h"

namespace navd::drv {

std::unique_ptr<Decoder> make_mag_decoder(const MagDecoderConfig& c) {
  switch (c.transport) {
    case MagTransport::Serial: return std::make_unique<SerialMagDecoder>(c);
    case MagTransport::Modbus: return std::make_unique<ModbusMagDecoder>(c);
    case MagTransport::Can: break;
  }
  return std::make_unique<CanMagDecoder>(c);
}

}  // namespace navd::drv

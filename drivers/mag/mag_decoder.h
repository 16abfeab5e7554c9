// The fluxgate decoder the config's transport selects.
#pragma once

#include <memory>

#include "drivers/decoder.h"
#include "drivers/mag/mag_config.h"

namespace navd::drv {

/// SerialMagDecoder, ModbusMagDecoder or CanMagDecoder; throws MagConfigError
/// for an invalid config.
std::unique_ptr<Decoder> make_mag_decoder(const MagDecoderConfig& c);

}  // namespace navd::drv

// MagDecoderConfig validation: each invalid member is refused with its key.
#include "drivers/mag/mag_config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "drivers/mag/mag_can.h"
#include "drivers/mag/mag_decoder.h"
#include "drivers/mag/mag_modbus.h"
#include "drivers/mag/mag_serial.h"

namespace navd::drv {
namespace {

struct BadCase {
  MagTransport transport;
  std::function<void(MagDecoderConfig&)> spoil;
  const char* key;
};

TEST(MagConfig, DefaultsOfEachTransportAreValid) {
  for (MagTransport t : {MagTransport::Serial, MagTransport::Modbus, MagTransport::Can}) {
    MagDecoderConfig c;
    c.transport = t;
    EXPECT_NO_THROW(validate(c));
    EXPECT_NE(make_mag_decoder(c), nullptr);
  }
}

TEST(MagConfig, EachInvalidMemberNamesItsKey) {
  const BadCase cases[] = {
      {MagTransport::Serial, [](auto& c) { c.latency_ns = -1; }, "mag.device.latency_ms"},
      {MagTransport::Serial, [](auto& c) { c.latency_ns = 2000000000; }, "mag.device.latency_ms"},
      {MagTransport::Can, [](auto& c) { c.range_nT = 0; }, "mag.device.range_nT"},
      {MagTransport::Serial, [](auto& c) { c.range_nT = NAN; }, "mag.device.range_nT"},
      {MagTransport::Serial, [](auto& c) { c.serial.baud = 0; }, "mag.device.serial.baud"},
      {MagTransport::Serial, [](auto& c) { c.serial.bits_per_char = 13; },
       "mag.device.serial.bits_per_char"},
      {MagTransport::Modbus, [](auto& c) { c.modbus.unit = 0; }, "mag.device.modbus.unit"},
      {MagTransport::Modbus, [](auto& c) { c.modbus.unit = 256; }, "mag.device.modbus.unit"},
      {MagTransport::Modbus, [](auto& c) { c.modbus.channels = 2; }, "mag.device.modbus.channels"},
      {MagTransport::Modbus, [](auto& c) { c.modbus.first_register = 65534; },
       "mag.device.modbus.first_register"},
      {MagTransport::Modbus, [](auto& c) { c.modbus.full_scale_V = -10; },
       "mag.device.modbus.full_scale_V"},
      {MagTransport::Modbus, [](auto& c) { c.modbus.scale_nT_per_V.y() = 0; },
       "mag.device.modbus.scale_nT_per_V"},
      {MagTransport::Modbus, [](auto& c) { c.modbus.offset_nT.z() = INFINITY; },
       "mag.device.modbus.offset_nT"},
      {MagTransport::Modbus, [](auto& c) { c.modbus.poll_rate_hz = 0; },
       "mag.device.modbus.poll_rate_hz"},
      {MagTransport::Can, [](auto& c) { c.can.base_id = 0x7FF; }, "mag.device.can.base_id"},
      {MagTransport::Can,
       [](auto& c) {
         c.can.extended = true;
         c.can.base_id = 0x1FFFFFFF;
       },
       "mag.device.can.base_id"},
  };
  for (const BadCase& b : cases) {
    SCOPED_TRACE(b.key);
    MagDecoderConfig c;
    c.transport = b.transport;
    b.spoil(c);
    try {
      make_mag_decoder(c);
      ADD_FAILURE() << "accepted";
    } catch (const MagConfigError& e) {
      EXPECT_EQ(e.key(), b.key);
      EXPECT_EQ(std::string(e.what()).rfind(std::string(b.key) + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(MagConfig, OnlyTheSelectedTransportsLayoutIsChecked) {
  MagDecoderConfig c;
  c.transport = MagTransport::Can;
  c.serial.baud = 0;
  c.modbus.channels = 9;
  EXPECT_NO_THROW(validate(c));
}

TEST(MagConfig, DecoderOfAnotherTransportRefusesTheConfig) {
  MagDecoderConfig c;
  c.transport = MagTransport::Can;
  EXPECT_THROW(SerialMagDecoder{c}, MagConfigError);
  EXPECT_THROW(ModbusMagDecoder{c}, MagConfigError);
  c.transport = MagTransport::Serial;
  EXPECT_THROW(CanMagDecoder{c}, MagConfigError);
}

TEST(MagConfig, Names) {
  EXPECT_EQ(parse_transport("serial"), MagTransport::Serial);
  EXPECT_EQ(parse_transport("modbus"), MagTransport::Modbus);
  EXPECT_EQ(parse_transport("can"), MagTransport::Can);
  EXPECT_EQ(parse_coding("twos_complement"), MagAdcCoding::TwosComplement);
  EXPECT_EQ(parse_coding("offset_binary"), MagAdcCoding::OffsetBinary);
  try {
    parse_transport("CAN");
    ADD_FAILURE() << "accepted";
  } catch (const MagConfigError& e) {
    EXPECT_EQ(e.key(), "mag.device.transport");
  }
  EXPECT_THROW(parse_coding("signed"), MagConfigError);
}

}  // namespace
}  // namespace navd::drv

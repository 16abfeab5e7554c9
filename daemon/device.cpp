#include "daemon/device.h"

#include <time.h>

#include <algorithm>
#include <type_traits>

#include "daemon/links.h"
#include "drivers/decoding_sink.h"
#include "drivers/gps/gps_serial_driver.h"
#include "drivers/imu/adc_card_poll.h"
#include "drivers/transport/clock.h"

namespace navd::daemon {
namespace {

constexpr std::int64_t kStepTimeout_ns = 100'000'000;

// A byte or frame stream (serial, CAN): one bounded poll a step.
template <class Transport, class Config>
class StreamDevice final : public Device {
 public:
  StreamDevice(std::string what, const Config& cfg, drv::Decoder& decoder, drv::SampleSink& out,
               drv::RecordSink* recorder)
      : joint_(decoder, out, recorder), transport_(cfg, joint_), decoder_(decoder), name_(std::move(what)) {}
  std::string name() const override { return name_; }
  void open() override { transport_.open(); }
  void step() override { transport_.poll(kStepTimeout_ns); }
  const drv::StreamHealth& health() const override { return transport_.health(); }
  drv::Decoder& decoder() override { return decoder_; }
  std::string clock_note() const override {
    if constexpr (std::is_same_v<Transport, drv::CanSocket>)
      return transport_.kernel_timestamps() ? "records carry the kernel's receive timestamps"
                                            : "no kernel timestamps (SO_TIMESTAMPNS refused): records carry the read time";
    return {};
  }

 private:
  drv::DecodingSink joint_;
  Transport transport_;
  drv::Decoder& decoder_;
  std::string name_;
};

// A register-mapped device (the ADC card, the fluxgate's ADC module): one
// read a step, at the link's poll rate on absolute deadlines.
template <class Poll>
class RegisterDevice final : public Device {
 public:
  RegisterDevice(std::string what, const drv::ModbusConfig& cfg, double rate_hz, drv::Decoder& decoder,
                 drv::SampleSink& out, drv::RecordSink* recorder, Poll poll)
      : joint_(decoder, out, recorder),
        client_(cfg, joint_),
        decoder_(decoder),
        period_ns_(std::max<std::int64_t>(1, static_cast<std::int64_t>(1e9 / rate_hz))),
        poll_(std::move(poll)),
        name_(std::move(what)) {}
  std::string name() const override { return name_; }
  void open() override {
    client_.open();
    next_ns_ = drv::monotonic_ns();
  }
  void step() override {
    next_ns_ += period_ns_;
    const std::int64_t now = drv::monotonic_ns();
    if (next_ns_ < now) next_ns_ = now;  // late: no burst of catch-up reads
    const timespec ts{static_cast<time_t>(next_ns_ / 1'000'000'000), static_cast<long>(next_ns_ % 1'000'000'000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    poll_(client_, decoder_, drv::monotonic_ns());
  }
  const drv::StreamHealth& health() const override { return client_.health(); }
  drv::Decoder& decoder() override { return decoder_; }

 private:
  drv::DecodingSink joint_;
  drv::ModbusClient client_;
  drv::Decoder& decoder_;
  const std::int64_t period_ns_;
  Poll poll_;
  std::int64_t next_ns_ = 0;
  std::string name_;
};

template <class Poll>
std::unique_ptr<Device> register_device(std::string what, const LinkConfig& l, std::uint16_t stream,
                                        drv::Decoder& decoder, drv::SampleSink& out, drv::RecordSink* recorder,
                                        Poll poll) {
  return std::make_unique<RegisterDevice<Poll>>(std::move(what), modbus_config(l, stream), l.poll_rate_hz, decoder,
                                                out, recorder, std::move(poll));
}

class GpsDevice final : public Device {
 public:
  GpsDevice(const NavdConfig& c, drv::SampleSink& out, drv::RecordSink* recorder)
      : driver_(serial_config(c.devices.gps_link, c.devices.gps.gps_stream), c.devices.gps,
                !c.devices.gps.hunt_bauds.empty(), out, recorder),
        path_(c.devices.gps_link.path) {}
  std::string name() const override { return "gps: serial " + path_; }
  void open() override { driver_.open(); }
  void step() override { driver_.poll(kStepTimeout_ns); }
  const drv::StreamHealth& health() const override { return driver_.port().health(); }
  drv::Decoder& decoder() override { return driver_.decoder(); }

 private:
  drv::GpsSerialDriver driver_;
  std::string path_;
};

std::string where(const LinkConfig& l) {
  switch (l.kind) {
    case LinkKind::Serial: return "serial " + l.path;
    case LinkKind::ModbusRtu: return "modbus rtu " + l.path;
    case LinkKind::ModbusTcp: return "modbus tcp " + l.host + ":" + std::to_string(l.port);
    case LinkKind::Can: return "can " + l.interface;
    case LinkKind::None: break;
  }
  return "none";
}

// The device on a sensor's link: a byte stream (serial, CAN) goes to the
// decoder as it comes; a register-mapped one is polled with `poll`. A link
// kind the config loader refuses for the sensor gives no device.
template <class Poll>
std::unique_ptr<Device> link_device(const char* sensor, const LinkConfig& l, std::uint16_t stream,
                                    drv::Decoder& decoder, drv::SampleSink& out, drv::RecordSink* recorder,
                                    Poll poll) {
  const std::string what = sensor + std::string(": ") + where(l);
  switch (l.kind) {
    case LinkKind::Serial:
      return std::make_unique<StreamDevice<drv::SerialPort, drv::SerialConfig>>(what, serial_config(l, stream),
                                                                              decoder, out, recorder);
    case LinkKind::ModbusRtu:
    case LinkKind::ModbusTcp:
      return register_device(what, l, stream, decoder, out, recorder, std::move(poll));
    case LinkKind::Can:
      return std::make_unique<StreamDevice<drv::CanSocket, drv::CanConfig>>(what, can_config(l, stream), decoder,
                                                                          out, recorder);
    case LinkKind::None: break;
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<Device> make_imu_device(const NavdConfig& c, drv::AdcImuDecoder& decoder, drv::SampleSink& out,
                                        drv::RecordSink* recorder) {
  const drv::AdcImuConfig& card = c.devices.imu;
  return link_device("imu", c.devices.imu_link, card.card_stream, decoder, out, recorder,
                     [card](drv::ModbusClient& m, drv::Decoder& d, std::int64_t now) {
                       drv::poll_adc_card(m, card, d, now);
                     });
}

std::unique_ptr<Device> make_gps_device(const NavdConfig& c, drv::SampleSink& out, drv::RecordSink* recorder) {
  if (c.devices.gps_link.kind != LinkKind::Serial) return nullptr;
  return std::make_unique<GpsDevice>(c, out, recorder);
}

std::unique_ptr<Device> make_mag_device(const NavdConfig& c, drv::Decoder& decoder, drv::SampleSink& out,
                                        drv::RecordSink* recorder) {
  const drv::MagDecoderConfig& m = c.devices.mag;
  return link_device("mag", c.devices.mag_link, m.stream, decoder, out, recorder,
                     [layout = m.modbus](drv::ModbusClient& link, drv::Decoder& d, std::int64_t now) {
                       drv::poll_registers(link, layout.first_register, layout.channels, d, now);
                     });
}

}  // namespace navd::daemon

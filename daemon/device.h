// One sensor as its driver thread drives it: a transport and its decoder
// (joined by drivers/decoding_sink.h), opened once and then stepped. A step
// reads or polls once, bounded by about 100 ms, so that the thread sees a stop
// request promptly; lost devices are reopened by the transports themselves,
// on their backoff, inside step().
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "config/config_loader.h"
#include "drivers/transport/stream_health.h"
#include "drivers/decoder.h"
#include "drivers/imu/adc_imu_decoder.h"

namespace navd::daemon {

class Device {
 public:
  virtual ~Device() = default;
  /// "gps: serial /dev/ttyUSB0" and the like.
  virtual std::string name() const = 0;
  /// Throws std::runtime_error naming the device when it cannot open.
  virtual void open() = 0;
  virtual void step() = 0;
  /// The transport's health: reopens so far, whether the stream is stale,
  /// and after how long a silence it is.
  virtual const drv::StreamHealth& health() const = 0;
  /// The device's decoder, for the driver thread (mark_stale, counters).
  virtual drv::Decoder& decoder() = 0;
  /// Where the records' times come from, for the log once open ("" when
  /// there is nothing to say): kernel timestamps or the read time.
  virtual std::string clock_note() const { return {}; }
};

/// The live device of each configured link (kind None: none), decoding into
/// `out`, every record first to `recorder` when not null. The decoders, the
/// sink and the recorder belong to the caller and must outlive the devices.
std::unique_ptr<Device> make_imu_device(const NavdConfig& c, drv::AdcImuDecoder& decoder, drv::SampleSink& out,
                                        drv::RecordSink* recorder);
std::unique_ptr<Device> make_gps_device(const NavdConfig& c, drv::SampleSink& out, drv::RecordSink* recorder);
std::unique_ptr<Device> make_mag_device(const NavdConfig& c, drv::Decoder& decoder, drv::SampleSink& out,
                                        drv::RecordSink* recorder);

}  // namespace navd::daemon

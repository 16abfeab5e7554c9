// The sensors of a config as decoders: the ADC card's IMU decoder with its
// calibration, the GPS decoder and the magnetometer's decoder, and which
// recorded stream goes to which (the [*.device] stream ids and edge lines).
// `navtool run --log` and `navd --replay` route a navlog's records through
// it; navd live hands each decoder to its sensor's driver thread.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "config/config_loader.h"
#include "drivers/gps/gps_decoder.h"
#include "drivers/imu/adc_imu_decoder.h"
#include "drivers/imu/calibration.h"

namespace navd::runtime {

struct CalibrationChoice {
  drv::ImuCalibration calibration;
  std::string source;  // its file, or the fallback's name
};

/// The IMU calibration: the config's imu.device.calibration_file (relative to
/// the config file's folder) when set, else `fallback_toml` (a navlog
/// header's, named `fallback_name`). Throws CalibrationFileError.
CalibrationChoice choose_calibration(const NavdConfig& cfg, const std::string& fallback_toml,
                                     const std::string& fallback_name);

class SensorSet {
 public:
  /// Throws std::invalid_argument when the calibration does not fit the card.
  SensorSet(const DevicesConfig& d, const drv::ImuCalibration& cal);

  /// The decoder of a recorded stream; nullptr for a stream no device has.
  drv::Decoder* route(std::uint16_t stream) const;

  drv::AdcImuDecoder& imu() { return imu_; }
  drv::gps::GpsDecoder& gps() { return gps_; }
  drv::Decoder& mag() { return *mag_; }
  /// "imu: name=value ...\ngps: ...\nmag: ...\n", counters that are not zero.
  std::string counters() const;

 private:
  drv::AdcImuDecoder imu_;
  drv::gps::GpsDecoder gps_;
  std::unique_ptr<drv::Decoder> mag_;
  std::map<std::uint16_t, drv::Decoder*> route_;
};

}  // namespace navd::runtime

// A raw GPS receiver capture (the bytes of a serial log: NMEA, UBX, NovAtel)
// as GPS samples through navd's own decoder (drivers/gps), the input of
// `navtool run --gps-format raw`. With no arrival clock in the file, the time
// of validity is the receiver's GPS time (ns since 1980-01-06, GPS time
// scale), the time base of IMU files mapped through a time-tag file
// (io/generic_imu.h).
#pragma once

#include <string>
#include <vector>

#include "core/samples.h"
#include "drivers/gps/gps_config.h"

namespace navd::runtime {

struct GpsCapture {
  std::vector<GpsSample> samples;
  std::string summary;  // epochs decoded, skipped and why
};

/// Throws std::runtime_error when the file cannot be read; epochs without an
/// ellipsoidal height or below c.min_fix are counted in the summary.
GpsCapture read_gps_capture(const std::string& path, const drv::gps::GpsDecoderConfig& c);

}  // namespace navd::runtime

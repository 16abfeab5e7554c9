// The devices of the simulated vehicle: the ADC card with its calibration,
// the GPS receiver and the fluxgate, as navd.toml's [*.device] sections and
// DIR/calibration.toml describe them, and as the raw recording
// (raw_writer.h) puts their data on their transports.
#pragma once

#include "config/devices.h"
#include "drivers/imu/adc_imu_encoder.h"
#include "drivers/imu/calibration.h"
#include "tools/sim/scenario.h"

namespace navd::sim {

/// The calibration file the simulator writes next to navd.toml.
constexpr const char* kCalibrationFile = "calibration.toml";
/// Height of the geoid above the ellipsoid at the simulated site, as the
/// receiver reports it (NMEA GGA, UBX hMSL): a constant, since only the sum
/// with the MSL altitude matters.
constexpr double kGeoidSeparation_m = 47.0;
/// The card's Modbus ring is read every this many scans.
constexpr int kScansPerRead = 3;

/// A plausible 16-bit, +-10 V card behind a tactical IMU: equations 2 and 3
/// with small non-linear and cross-axis terms, charge injection of 0.2 % from
/// the previous channel, linear temperature channels, the scenario's
/// accelerometer thermal model and a first-order gyro one.
drv::ImuCalibration sim_calibration(const Scenario& sc, const ThermalModel& accel_thermal);

/// The [*.device] sections matching the scenario's [raw] choices; the
/// settings derived from other keys are left to derive_device_settings.
DevicesConfig sim_devices(const Scenario& sc);

/// How the simulated card's records are timed on its transport.
drv::AdcEncoderOptions sim_imu_encoder(const Scenario& sc);

}  // namespace navd::sim

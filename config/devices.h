// The sensors as navd reaches them on the vehicle: for each of the IMU's ADC
// card, the GPS receiver and the magnetometer, the link (which transport,
// where), the decoder's settings (drivers/) and the optional edge line
// (data-ready, PPS). Read from the [imu.device], [gps.device] and
// [mag.device] sections (docs/config.md); `navtool run --log` uses the
// decoder settings, the daemon also the links.
#pragma once

#include <string>

#include "drivers/gps/gps_config.h"
#include "drivers/imu/adc_config.h"
#include "drivers/mag/mag_config.h"
#include "drivers/serial_line.h"

namespace navd {

enum class LinkKind { None, Serial, ModbusRtu, ModbusTcp, Can };

/// How a device is reached. kind None: no live device (files and navlogs
/// still decode with the device's settings).
struct LinkConfig {
  LinkKind kind = LinkKind::None;
  std::string path;  // tty: serial and modbus_rtu
  drv::SerialLine line{115200};
  drv::FlowControl flow = drv::FlowControl::None;  // serial
  std::string host = "127.0.0.1";                  // modbus_tcp
  int port = 502;
  int unit = 1;  // Modbus unit (slave) id
  double response_timeout_s = 0.1;
  double poll_rate_hz = 50.0;  // Modbus: reads per second
  std::string interface = "can0";
};

/// A GPIO line whose edges are recorded (libgpiod v1.6 names).
struct EdgeLineConfig {
  bool enabled = false;
  std::string chip = "gpiochip0";
  int line = 0;
};

struct DevicesConfig {
  LinkConfig imu_link;
  drv::AdcImuConfig imu;
  EdgeLineConfig imu_data_ready;
  std::string imu_calibration_file;  // relative paths: to the config file's folder

  LinkConfig gps_link;
  drv::gps::GpsDecoderConfig gps;
  EdgeLineConfig gps_pps;

  LinkConfig mag_link;
  drv::MagDecoderConfig mag;
};

struct NavdConfig;

/// Sets the decoder settings that follow from other keys: the IMU decoder
/// applies the accelerometer thermal model only without the filter's
/// temperature states, the data-ready flag follows its edge line, and the
/// fluxgate's character time, Modbus unit and poll rate come from its link.
/// The loader calls it; so must code that builds a config by hand.
void derive_device_settings(NavdConfig& c);

}  // namespace navd

#include "tools/sim/sim_devices.h"

#include <cmath>

#include "core/units.h"

namespace navd::sim {
namespace {

constexpr double kReadLatency_s = 0.5e-3;  // Modbus TCP round trip on the vehicle's network

// One axis' fit with a covariance of 1e-6 relative (plus a floor): what a
// least-squares fit on a tilt or turn table leaves.
drv::AxisFit fit(std::vector<double> c) {
  drv::AxisFit f;
  f.covariance = Eigen::MatrixXd::Zero(c.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double s = 1e-6 * std::abs(c[i]) + 1e-9;
    f.covariance(i, i) = s * s;
  }
  f.c = std::move(c);
  return f;
}

}  // namespace

drv::ImuCalibration sim_calibration(const Scenario& sc, const ThermalModel& accel_thermal) {
  drv::ImuCalibration cal;
  cal.serial = 20260001;
  cal.device_model = "navtool sim ADC card";
  cal.date = "simulated";
  // +-4 g and +-100 deg/s over +-10 V; C0 the volts-to-units offset, then
  // the paper's non-linear and cross-axis terms at a few 1e-4 of full scale.
  const double ka = 0.4 * kG0_mps2, kg = 10.0 * kDegToRad;
  for (int i = 0; i < 3; ++i) {
    const double s = 1.0 + 0.01 * (i - 1);
    cal.accel[i] = fit({0.02 * s, ka * s, 2e-4, -3e-5, 1e-6, 4e-3 * s, 1e-5, -3e-3, -1e-5, 2e-5,
                        -1e-5, 1e-5});
    cal.gyro[i] = fit({2e-4 * s, kg * s, 1e-6, 2e-7, 1e-4 * s, -5e-5, 1e-6, -1e-6, 5e-7});
    cal.accel_mfr[i] = fit({cal.accel[i].c[0], cal.accel[i].c[1]});
    cal.gyro_mfr[i] = fit({cal.gyro[i].c[0], cal.gyro[i].c[1]});
    cal.accel_temp[i] = cal.gyro_temp[i] = {25.0, 10.0};  // -75 .. 125 degC over +-10 V
  }
  cal.has_paper = cal.has_manufacturer = true;
  cal.has_accel_temp = cal.has_gyro_temp = true;
  const drv::AdcImuConfig card = sim_devices(sc).imu;
  cal.kappa.fill(2e-3);
  cal.kappa[card.scan_order[0]] = 0.0;  // the converter rests between scans
  cal.accel_thermal = accel_thermal;
  cal.accel_thermal.T_ref_C = cal.gyro_thermal.T_ref_C = sc.temperature.reference_C;
  cal.gyro_thermal.order = 1;
  cal.gyro_thermal.c.col(0) = Eigen::Vector3d(2e-7, -1e-7, 1.5e-7);  // ~0.03 deg/h per degC
  return cal;
}

DevicesConfig sim_devices(const Scenario& sc) {
  DevicesConfig d;
  drv::AdcImuConfig& imu = d.imu;
  imu.scan_rate_hz = sc.imu.rate_hz;
  imu.read_latency_s = kReadLatency_s;
  d.imu_link.kind = sc.raw.imu_can ? LinkKind::Can : LinkKind::ModbusTcp;
  d.imu_link.host = "192.168.1.50";
  d.imu_link.poll_rate_hz = sc.imu.rate_hz / kScansPerRead;
  d.imu_data_ready = {sc.raw.data_ready, "gpiochip0", 17};
  d.imu_calibration_file = kCalibrationFile;

  d.gps_link.kind = LinkKind::Serial;
  d.gps_link.path = "/dev/ttyUSB0";
  d.gps.protocol = sc.raw.gps_protocol;
  d.gps.latency_s = sc.gps.latency_s;
  d.gps.default_sigma_h_m = sc.gps.sigma_horizontal_m;
  d.gps.default_sigma_up_m = sc.gps.sigma_vertical_m;
  d.gps.default_sigma_v_mps = sc.gps.sigma_velocity_mps;
  d.gps_pps = {sc.raw.pps, "gpiochip0", 18};

  d.mag.transport = sc.raw.mag_frames;
  switch (sc.raw.mag_frames) {
    case drv::MagTransport::Serial:
      d.mag_link.kind = LinkKind::Serial;
      d.mag_link.path = "/dev/ttyUSB1";
      break;
    case drv::MagTransport::Modbus:
      d.mag_link.kind = LinkKind::ModbusTcp;
      d.mag_link.host = "192.168.1.51";
      d.mag_link.poll_rate_hz = sc.mag.rate_hz;
      break;
    case drv::MagTransport::Can:
      d.mag_link.kind = LinkKind::Can;
      break;
  }
  return d;
}

drv::AdcEncoderOptions sim_imu_encoder(const Scenario& sc) {
  drv::AdcEncoderOptions o;
  o.transport = sc.raw.imu_can ? drv::AdcEncoderOptions::Transport::Can
                               : drv::AdcEncoderOptions::Transport::Modbus;
  o.scans_per_read = kScansPerRead;
  o.read_latency_s = kReadLatency_s;
  o.data_ready_line = 17;
  return o;
}

}  // namespace navd::sim

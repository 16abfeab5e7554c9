#include "tools/sim/raw_writer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "drivers/gps/gps_encode.h"
#include "drivers/gps/gps_time.h"
#include "drivers/imu/adc_imu_encoder.h"
#include "drivers/imu/calibration_file.h"
#include "drivers/mag/mag_encode.h"
#include "drivers/navlog/navlog_writer.h"
#include "tools/sim/sim_devices.h"

namespace navd::sim {
namespace {

using drv::RawRecord;
using drv::RecordKind;

struct Owned {
  std::int64_t t_ns;
  std::uint16_t stream;
  RecordKind kind;
  std::vector<std::uint8_t> bytes;
};

// Collects every stream's records; they are written in time order at the end
// (the devices' records interleave as they would on the vehicle).
class Collector final : public drv::RecordSink {
 public:
  void record(const RawRecord& r) override {
    records.push_back({r.t_ns, r.stream, r.kind, {r.data, r.data + r.size}});
  }
  void add(std::int64_t t_ns, std::uint16_t stream, RecordKind kind,
           const std::vector<std::uint8_t>& bytes) {
    records.push_back({t_ns, stream, kind, bytes});
  }
  std::vector<Owned> records;
};

// The encoder adds the calibration's thermal bias (it is the sensor's); the
// simulated samples already carry it, so it comes off first.
ImuSample without_thermal_bias(ImuSample s, const drv::ImuCalibration& cal) {
  if (!s.has_temperature) return s;
  s.f_b_mps2 -= cal.accel_thermal.bias(s.temp_a_C);
  s.w_ib_b_radps -= cal.gyro_thermal.bias(s.temp_a_C);
  return s;
}

void add_imu(const Simulation& sim, Collector& out) {
  drv::AdcImuEncoder enc(sim.config.devices.imu, sim.imu_calibration,
                         sim_imu_encoder(sim.scenario));
  for (const ImuSample& s : sim.imu) enc.push(without_thermal_bias(s, sim.imu_calibration), out);
  enc.finish(out);
}

drv::gps::GpsEpoch epoch_of(const GpsSample& g, std::int64_t gps0_ns, drv::gps::GpsProtocol p,
                            int leap_s) {
  drv::gps::GpsEpoch e;
  e.protocol = p;
  e.gps_ns = gps0_ns + g.t_ns;
  e.leap_s = leap_s;
  e.t_rx_ns = g.t_rx_ns;
  e.lat_rad = g.lat_rad;
  e.lon_rad = g.lon_rad;
  e.h_m = g.h_m;
  e.alt_msl_m = g.h_m - kGeoidSeparation_m;
  e.v_ne_mps = g.v_n_mps.head<2>();
  e.v_d_mps = g.v_n_mps.z();
  e.fix = g.fix;
  e.num_sv = 14;
  e.hdop = 0.7;
  e.vdop = 1.1;
  e.pdop = 1.3;
  e.sigma_r_n_m = g.sigma_r_n_m;
  e.sigma_v_mps = g.sigma_v_mps;
  return e;
}

void add_gps(const Simulation& sim, Collector& out) {
  const drv::gps::GpsDecoderConfig& c = sim.config.devices.gps;
  const std::int64_t gps0 = gps_start_ns(sim);
  std::vector<std::uint8_t> bytes;
  for (const GpsSample& g : sim.gps) {
    bytes.clear();
    drv::gps::encode_epoch(c.protocol, epoch_of(g, gps0, c.protocol, c.leap_seconds), bytes);
    out.add(g.t_rx_ns, c.gps_stream, RecordKind::SerialBytes, bytes);
  }
  if (!sim.config.devices.gps_pps.enabled || sim.gps.empty()) return;
  // The top of every GPS second: gps0 is whole, so at whole simulation seconds.
  const auto line = static_cast<std::uint32_t>(sim.config.devices.gps_pps.line);
  drv::encode_gpio(line, c.pps_rising, bytes);
  for (std::int64_t t = 0; t <= sim.gps.back().t_rx_ns; t += kNsPerS)
    out.add(t, c.pps_stream, RecordKind::GpioEdge, bytes);
}

void add_mag(const Simulation& sim, Collector& out) {
  const drv::MagDecoderConfig& c = sim.config.devices.mag;
  const double char_ns = 1e9 * c.serial.bits_per_char / c.serial.baud;
  std::vector<std::uint8_t> bytes;
  std::array<std::vector<std::uint8_t>, 2> frames;
  std::uint16_t seq = 0;
  for (const MagSample& m : sim.mag) {
    const std::int64_t t = m.t_ns + c.latency_ns;
    switch (c.transport) {
      case drv::MagTransport::Serial:
        drv::encode_mag_ascii(m.B_m_nT, seq, std::nan(""), bytes);
        // A read ends with the frame's last byte; the decoder dates the '$'
        // back from there by the character time.
        out.add(t + std::llround(static_cast<double>(bytes.size() - 1) * char_ns), c.stream,
                RecordKind::SerialBytes, bytes);
        break;
      case drv::MagTransport::Modbus:
        drv::encode_mag_modbus(c.modbus, m.B_m_nT, bytes);
        out.add(t, c.stream, RecordKind::ModbusRegisters, bytes);
        break;
      case drv::MagTransport::Can:
        drv::encode_mag_can(c.can, m.B_m_nT, seq, std::nan(""), c.range_nT, frames);
        out.add(t, c.stream, RecordKind::CanFrame, frames[0]);
        out.add(t + 130'000, c.stream, RecordKind::CanFrame, frames[1]);
        break;
    }
    ++seq;
  }
}

}  // namespace

std::int64_t gps_start_ns(const Simulation& sim) {
  const double y = sim.scenario.decimal_year;
  const int year = static_cast<int>(std::floor(y));
  const std::int64_t day0 = drv::gps::days_from_civil(year, 1, 1);
  const std::int64_t days = drv::gps::days_from_civil(year + 1, 1, 1) - day0;
  const auto utc_s = static_cast<std::int64_t>(std::floor((y - year) * days * 86400.0));
  return drv::gps::utc_to_gps_ns(day0 + utc_s / 86400, utc_s % 86400 * 1000,
                                 sim.config.devices.gps.leap_seconds);
}

void write_raw_navlog(const Simulation& sim, const std::string& path) {
  Collector all;
  add_imu(sim, all);
  add_gps(sim, all);
  add_mag(sim, all);
  std::stable_sort(all.records.begin(), all.records.end(),
                   [](const Owned& a, const Owned& b) { return a.t_ns < b.t_ns; });

  drv::navlog::Header h;
  h.created_unix_ns = drv::gps::gps_ns_to_unix_ns(gps_start_ns(sim), sim.config.devices.gps.leap_seconds);
  h.creator = "navtool sim --scenario " + sim.scenario.name + " --seed " + std::to_string(sim.seed);
  h.config_toml = to_toml(sim.config);
  std::ostringstream cal;
  drv::write_calibration(sim.imu_calibration, cal);
  h.calibration_toml = cal.str();
  auto w = drv::navlog::NavlogWriter::create(path, h);
  for (const Owned& r : all.records)
    w->record({r.stream, r.kind, r.t_ns, r.bytes.data(), r.bytes.size()});
  w->close();
}

}  // namespace navd::sim

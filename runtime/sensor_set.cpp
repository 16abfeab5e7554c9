#include "runtime/sensor_set.h"

#include <filesystem>
#include <sstream>

#include "drivers/imu/calibration_file.h"
#include "drivers/mag/mag_decoder.h"

namespace navd::runtime {
namespace {

void print_counters(std::ostringstream& s, const char* name, const drv::Decoder& d) {
  s << name << ":";
  d.visit_counters([&s](const char* n, std::uint64_t v) {
    if (v) s << ' ' << n << '=' << v;
  });
  s << '\n';
}

}  // namespace

CalibrationChoice choose_calibration(const NavdConfig& cfg, const std::string& fallback_toml,
                                     const std::string& fallback_name) {
  const std::string& file = cfg.devices.imu_calibration_file;
  if (file.empty()) return {drv::parse_calibration(fallback_toml, fallback_name), fallback_name};
  std::filesystem::path p(file);
  if (p.is_relative() && !cfg.source.empty()) p = std::filesystem::path(cfg.source).parent_path() / p;
  return {drv::read_calibration(p.string()), p.string()};
}

SensorSet::SensorSet(const DevicesConfig& d, const drv::ImuCalibration& cal)
    : imu_(d.imu, cal), gps_(d.gps), mag_(drv::make_mag_decoder(d.mag)) {
  route_ = {{d.imu.card_stream, &imu_}, {d.gps.gps_stream, &gps_}, {d.mag.stream, mag_.get()}};
  if (d.imu_data_ready.enabled) route_[d.imu.data_ready_stream] = &imu_;
  if (d.gps_pps.enabled) route_[d.gps.pps_stream] = &gps_;
}

drv::Decoder* SensorSet::route(std::uint16_t stream) const {
  const auto it = route_.find(stream);
  return it == route_.end() ? nullptr : it->second;
}

std::string SensorSet::counters() const {
  std::ostringstream s;
  print_counters(s, "imu", imu_);
  print_counters(s, "gps", gps_);
  print_counters(s, "mag", *mag_);
  return s.str();
}

}  // namespace navd::runtime

#include "tools/post/log_inputs.h"

#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "drivers/gps/gps_decoder.h"
#include "drivers/imu/adc_imu_decoder.h"
#include "drivers/imu/calibration_file.h"
#include "drivers/mag/mag_decoder.h"
#include "drivers/navlog/navlog_reader.h"

namespace navd::post {
namespace {

class Collect final : public drv::SampleSink {
 public:
  explicit Collect(RunInputs& in) : in_(in) {}
  void imu(const drv::ImuReading& r) override {
    in_.imu.push_back(r.payload);
    if (r.meta.flags & drv::kSaturated) ++saturated;
  }
  void gps(const drv::GpsReading& r) override { in_.gps.push_back(r.payload); }
  void mag(const drv::MagReading& r) override { in_.mag.push_back(r.payload); }
  std::uint64_t saturated = 0;

 private:
  RunInputs& in_;
};

std::string folder_of(const std::string& path) {
  return std::filesystem::path(path).parent_path().string();
}

void print_counters(std::ostringstream& s, const char* name, const drv::Decoder& d) {
  s << name << ":";
  d.visit_counters([&s](const char* n, std::uint64_t v) {
    if (v) s << ' ' << n << '=' << v;
  });
  s << '\n';
}

}  // namespace

NavdConfig config_from_log(const std::string& navlog_path) {
  const auto reader = drv::navlog::NavlogReader::open(navlog_path);
  NavdConfig c = parse_config(reader.header().config_toml, navlog_path + " (header)");
  // Recorded together: the header's calibration goes with the header's config.
  c.devices.imu_calibration_file.clear();
  return c;
}

LogInputs read_log_inputs(const NavdConfig& cfg, const std::string& navlog_path) {
  auto reader = drv::navlog::NavlogReader::open(navlog_path);
  LogInputs out;
  const DevicesConfig& d = cfg.devices;
  if (!d.imu_calibration_file.empty()) {
    std::filesystem::path p(d.imu_calibration_file);
    if (p.is_relative() && !cfg.source.empty()) p = std::filesystem::path(folder_of(cfg.source)) / p;
    out.calibration_source = p.string();
    out.calibration = drv::read_calibration(out.calibration_source);
  } else {
    out.calibration_source = navlog_path + " (header)";
    out.calibration = drv::parse_calibration(reader.header().calibration_toml, out.calibration_source);
  }
  drv::AdcImuDecoder imu(d.imu, out.calibration);
  drv::gps::GpsDecoder gps(d.gps);
  const std::unique_ptr<drv::Decoder> mag = drv::make_mag_decoder(d.mag);
  std::map<std::uint16_t, drv::Decoder*> route{{d.imu.card_stream, &imu},
                                               {d.gps.gps_stream, &gps},
                                               {d.mag.stream, mag.get()}};
  if (d.imu_data_ready.enabled) route[d.imu.data_ready_stream] = &imu;
  if (d.gps_pps.enabled) route[d.gps.pps_stream] = &gps;

  Collect sink(out.inputs);
  std::map<std::uint16_t, std::uint64_t> per_stream, unused;
  drv::RawRecord r;
  while (reader.next(r)) {
    ++per_stream[r.stream];
    const auto it = route.find(r.stream);
    if (it == route.end()) {
      ++unused[r.stream];
      continue;
    }
    it->second->feed(r, sink);
  }

  std::ostringstream s;
  s << navlog_path << ": " << reader.stats().records << " records;";
  for (const auto& [stream, n] : per_stream) s << " stream " << stream << ": " << n << ';';
  s << " calibration from " << out.calibration_source << "\n";
  print_counters(s, "imu", imu);
  print_counters(s, "gps", gps);
  print_counters(s, "mag", *mag);
  out.summary = s.str();
  if (!imu.device_warning().empty()) out.warnings.push_back(imu.device_warning());
  for (const auto& [stream, n] : unused)
    out.warnings.push_back("stream " + std::to_string(stream) + ": " + std::to_string(n) +
                           " records no device of the config decodes (edge lines disabled?)");
  if (reader.stats().bad_regions)
    out.warnings.push_back(std::to_string(reader.stats().bad_regions) + " damaged stretches (" +
                           std::to_string(reader.stats().bytes_skipped) + " bytes) skipped");
  if (reader.tail().torn)
    out.warnings.push_back("torn tail at offset " + std::to_string(reader.tail().offset) + ": " +
                           std::to_string(reader.tail().bytes_lost) +
                           " bytes after the last complete record");
  if (sink.saturated)
    out.warnings.push_back(std::to_string(sink.saturated) + " IMU samples with a channel at a rail");
  return out;
}

NavdConfig config_for_decoded(const NavdConfig& cfg, const drv::ImuCalibration& cal) {
  NavdConfig c = cfg;
  if (cal.accel_thermal.order > 0) c.filter.imu.thermal = cal.accel_thermal;
  if (!c.filter.states.accel_temp) c.filter.imu.thermal.order = 0;
  return c;
}

}  // namespace navd::post

#include "runtime/log_inputs.h"

#include <sstream>

#include "config/thermal_rule.h"
#include "drivers/navlog/navlog_reader.h"
#include "runtime/calibration_prior.h"
#include "runtime/sensor_set.h"

namespace navd::runtime {
namespace {

class Collect final : public drv::SampleSink {
 public:
  explicit Collect(RunInputs& in) : in_(in) {}
  void imu(const drv::ImuReading& r) override {
    in_.imu.push_back(flagged(r));
    if (r.meta.flags & drv::kSaturated) ++saturated;
  }
  void gps(const drv::GpsReading& r) override { in_.gps.push_back(flagged(r)); }
  void mag(const drv::MagReading& r) override { in_.mag.push_back(flagged(r)); }
  std::uint64_t saturated = 0;

 private:
  // The filter acts on the drivers' flags (docs/filter.md, "Flagged samples").
  template <class P>
  static P flagged(const drv::Stamped<P>& r) {
    P p = r.payload;
    p.flags.saturated = (r.meta.flags & drv::kSaturated) != 0;
    p.flags.stale = (r.meta.flags & drv::kStale) != 0;
    return p;
  }
  RunInputs& in_;
};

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
  CalibrationChoice cal = choose_calibration(cfg, reader.header().calibration_toml, navlog_path + " (header)");
  out.calibration = std::move(cal.calibration);
  out.calibration_source = std::move(cal.source);
  SensorSet sensors(cfg.devices, out.calibration);
  out.inputs.imu_compensated = decoder_removes_thermal_bias(cfg.filter);

  Collect sink(out.inputs);
  std::map<std::uint16_t, std::uint64_t> per_stream, unused;
  drv::RawRecord r;
  while (reader.next(r)) {
    ++per_stream[r.stream];
    if (drv::Decoder* d = sensors.route(r.stream)) d->feed(r, sink);
    else ++unused[r.stream];
  }

  std::ostringstream s;
  s << navlog_path << ": " << reader.stats().records << " records;";
  for (const auto& [stream, n] : per_stream) s << " stream " << stream << ": " << n << ';';
  s << " calibration from " << out.calibration_source << "\n";
  const std::string prior = describe(uncertainty_at_rest(cfg, out.calibration));
  if (!prior.empty()) s << prior << "\n";
  s << sensors.counters();
  out.summary = s.str();
  if (!sensors.imu().device_warning().empty()) out.warnings.push_back(sensors.imu().device_warning());
  for (const auto& [stream, n] : unused)
    out.warnings.push_back("stream " + std::to_string(stream) + ": " + std::to_string(n) +
                           " records no device of the config decodes (edge lines disabled?)");
  if (reader.stats().bad_regions)
    out.warnings.push_back(std::to_string(reader.stats().bad_regions) + " damaged stretches (" +
                           std::to_string(reader.stats().bytes_skipped) + " bytes) skipped");
  if (reader.tail().torn)
    out.warnings.push_back("torn tail at offset " + std::to_string(reader.tail().offset) + ": " +
                           std::to_string(reader.tail().bytes_lost) + " bytes after the last complete record");
  if (sink.saturated)
    out.warnings.push_back(std::to_string(sink.saturated) + " IMU samples with a channel at a rail");
  return out;
}

NavdConfig config_for_decoded(const NavdConfig& cfg, const drv::ImuCalibration& cal) {
  NavdConfig c = cfg;
  if (cal.accel_thermal.order > 0) c.filter.imu.thermal = cal.accel_thermal;
  c.filter.imu.calibration_prior = calibration_prior(uncertainty_at_rest(cfg, cal));
  return c;
}

}  // namespace navd::runtime

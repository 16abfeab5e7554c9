#include "runtime/status_report.h"

#include <algorithm>

#include "runtime/json_writer.h"
#include "runtime/solution_csv.h"

namespace navd::runtime {
namespace {

void write_sensors(JsonWriter& w, const StatusReport& r) {
  w.begin_array("sensors");
  for (int i = 0; i < std::min(r.n_sensors, kMaxStatusSensors); ++i) {
    const SensorStatus& s = r.sensors[i];
    w.begin_object().string("name", s.name).number("rate_hz", s.rate_hz, 2).number("age_s", s.age_s, 3);
    w.integer("decode_errors", s.decode_errors).boolean("stale", s.stale).boolean("stalled", s.stalled);
    w.integer("reconnects", s.reconnects).number("temperature_C", s.temperature_C, 2).end_object();
  }
  w.end_array();
}

void write_queues(JsonWriter& w, const StatusReport& r) {
  w.begin_array("queues");
  for (int i = 0; i < std::min(r.n_queues, kMaxStatusQueues); ++i) {
    const QueueStatus& q = r.queues[i];
    w.begin_object().string("name", q.name).integer("capacity", q.capacity);
    w.integer("high_water", q.high_water).integer("drops", q.drops).end_object();
  }
  w.end_array();
}

void write_per_type(JsonWriter& w, const char* key, const std::int64_t (&n)[kMeasTypeCount]) {
  w.begin_object(key);
  for (int t = 0; t < kMeasTypeCount; ++t) w.integer(meas_type_name(static_cast<MeasType>(t)), n[t]);
  w.end_object();
}

void write_filter(JsonWriter& w, const NavCounters& c) {
  w.begin_object("filter");
  w.integer("imu_samples", c.imu_samples).integer("imu_gaps", c.imu_gaps);
  w.integer("imu_rejected", c.imu_rejected).integer("imu_temp_invalid", c.imu_temp_invalid);
  w.integer("gps_received", c.gps_received);
  w.integer("gps_invalid", c.gps_invalid).integer("gps_late", c.gps_late);
  w.integer("gps_dropped", c.gps_dropped).integer("gps_resets", c.gps_resets);
  w.integer("gps_inflations", c.gps_inflations).number("gps_sigma_scale", c.gps_sigma_scale, 4);
  w.number("gps_velocity_sigma_scale", c.gps_velocity_sigma_scale, 4).number("imu_noise_scale", c.imu_noise_scale, 4);
  w.integer("mag_received", c.mag_received).integer("mag_invalid", c.mag_invalid);
  w.integer("mag_late", c.mag_late).integer("mag_dropped", c.mag_dropped);
  w.integer("mag_gate_magnitude", c.mag_gate_magnitude).integer("mag_gate_dip", c.mag_gate_dip);
  w.integer("updates", c.updates).integer("iterations", c.iterations);
  w.integer("numerical_faults", c.numerical_faults);
  write_per_type(w, "fused", c.fused);
  write_per_type(w, "rejected", c.rejected);
  w.end_object();
}

void write_sensor_errors(JsonWriter& w, const StatusReport& r) {
  w.begin_array("sensor_errors");
  for (int i = 0; i < std::min(r.n_sensor_errors, kMaxStates); ++i) {
    const SensorErrorStatus& e = r.sensor_errors[i];
    w.begin_object().string("name", e.name).number("value", e.value, 9);
    w.number("sigma", e.sigma, 9).end_object();
  }
  w.end_array();
}

void write_recorder(JsonWriter& w, const RecorderStatus& rec) {
  w.begin_object("recorder").string("state", rec.state).string("file", rec.file);
  w.integer("bytes", rec.bytes).integer("drops", rec.drops).integer("rotations", rec.rotations).end_object();
}

void write_daemon(JsonWriter& w, const StatusReport& r) {
  const DaemonFigures& d = r.daemon;
  w.begin_object("daemon").number("uptime_s", r.uptime_s, 1).number("cpu_percent", d.cpu_percent, 2);
  w.number("latency_p50_ms", d.latency_p50_ms, 3).number("latency_p99_ms", d.latency_p99_ms, 3);
  w.number("tick_jitter_p50_ms", d.tick_jitter_p50_ms, 3).number("tick_jitter_p99_ms", d.tick_jitter_p99_ms, 3);
  w.end_object();
}

}  // namespace

void set_sensor_errors(const Solution& s, const StateLayout& L, StatusReport& report) {
  int n = 0;
  double v[6];
  for_each_sensor_block(L, [&](Block b) {
    block_values(s.estimate, b, v);
    for (int k = 0; k < block_size(b) && n < kMaxStates; ++k, ++n) {
      const int i = L.at(b) + k;
      report.sensor_errors[n] = {L.state_name(i), v[k], s.sigma(i)};
    }
  });
  report.n_sensor_errors = n;
}

std::size_t encode_status(const StatusReport& r, const char* device, char* buf, std::size_t capacity) {
  JsonWriter w(buf, capacity);
  w.begin_object().string("class", "STATUS").integer("navd_schema", kNavdSchema).string("device", device);
  w.string("navd_mode", nav_status_name(r.mode)).number("t_mono_s", ns_to_s(r.t_ns), 6);
  write_gps_time(w, r.time);
  write_sensors(w, r);
  write_queues(w, r);
  write_filter(w, r.filter);
  write_sensor_errors(w, r);
  write_recorder(w, r.recorder);
  write_daemon(w, r);
  w.end_object();
  return w.ok() ? w.size() : 0;
}

}  // namespace navd::runtime

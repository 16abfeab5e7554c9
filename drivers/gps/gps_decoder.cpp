#include "drivers/gps/gps_decoder.h"

namespace navd::drv::gps {
namespace {
const GpsDecoderConfig& validated(const GpsDecoderConfig& c) {
  validate(c);
  return c;
}
}  // namespace

GpsSample to_gps_sample(const GpsEpoch& e, std::int64_t t_valid_ns, const GpsDecoderConfig& c) {
  GpsSample s;
  s.t_ns = t_valid_ns;
  s.t_rx_ns = e.t_rx_ns;
  s.lat_rad = e.lat_rad;
  s.lon_rad = e.lon_rad;
  s.h_m = *e.h_m;
  s.v_n_mps = e.v_n_mps();
  s.has_velocity = e.v_ne_mps.has_value();
  s.has_vertical_velocity = e.v_d_mps.has_value();
  s.sigma_r_n_m = e.sigma_r_n_m.value_or(Eigen::Vector3d(
      c.default_sigma_h_m, c.default_sigma_h_m, c.default_sigma_up_m));
  s.sigma_v_mps = e.sigma_v_mps.value_or(c.default_sigma_v_mps);
  s.fix = e.fix;
  s.has_gps_time = true;
  s.gps_time_ns = e.gps_ns;
  s.leap_s = e.leap_s;
  return s;
}

GpsDecoder::GpsDecoder(const GpsDecoderConfig& config)
    : config_(validated(config)),
      decoder_(config.protocol, config.leap_seconds),
      clock_(config.latency_s, config.clock_window) {}

void GpsDecoder::feed(const RawRecord& r, SampleSink& out) {
  if (r.stream == config_.gps_stream && r.kind == RecordKind::SerialBytes) {
    sink_ = &out;
    decoder_.feed(r.data, r.size, r.t_ns, *this);
    sink_ = nullptr;
    return;
  }
  if (r.stream == config_.pps_stream) {
    const auto edge = as_gpio(r);
    if (edge && edge->rising == config_.pps_rising) clock_.pps_edge(r.t_ns);
    if (edge) return;
  }
  ++other_records_;
}

void GpsDecoder::mark_stale(std::int64_t) {
  // Bytes before the loss cannot complete a packet with bytes after it. The
  // open epoch stays open: the next cycle's time closes and hands it on.
  decoder_.abandon_packet();
  stale_ = true;
}

void GpsDecoder::epoch(const GpsEpoch& e) {
  if (!e.h_m) {  // no ellipsoidal height (RMC or GLL alone, an empty geoid separation)
    ++no_height_;
    return;
  }
  if (fix_rank(e.fix) < fix_rank(config_.min_fix)) {
    ++below_min_fix_;
    return;
  }
  const std::int64_t t_valid = clock_.epoch(e.gps_ns, e.t_rx_ns);
  GpsReading r;
  r.meta.source = Source::Gps;
  r.meta.stream = config_.gps_stream;
  r.meta.seq = seq_++;
  r.meta.t_valid_ns = t_valid;
  r.meta.t_arrival_ns = e.t_rx_ns;
  r.meta.flags = stale_ ? kStale : 0u;
  stale_ = false;
  r.payload = to_gps_sample(e, t_valid, config_);
  if (sink_) sink_->gps(r);
}

void GpsDecoder::visit_counters(const CounterVisitor& v) const {
  const LexerCounters& l = decoder_.lexer_counters();
  v("nmea_packets", l.nmea);
  v("ubx_packets", l.ubx);
  v("novatel_packets", l.novatel);
  v("checksum_errors", l.checksum_errors);
  v("length_errors", l.length_errors);
  v("garbage_bytes", l.garbage_bytes);
  const ParseCounters& p = decoder_.parse_counters();
  v("unparsed_packets", p.unparsed);
  const AssemblerCounters& a = decoder_.assembler_counters();
  v("epochs", a.epochs);
  v("epochs_no_time", a.no_time);
  v("epochs_no_position", a.no_position);
  v("late_messages", a.late);
  v("nmea_ignored", a.nmea_ignored);
  v("leap_second_changes", a.leap_changes);
  v("below_min_fix", below_min_fix_);
  v("epochs_no_height", no_height_);
  const GpsClockCounters& c = clock_.counters();
  v("pps_edges", c.pps_edges);
  v("pps_paired", c.pps_paired);
  v("pps_ambiguous", c.pps_ambiguous);
  v("epochs_pps", c.epochs_pps);
  v("epochs_coarse", c.epochs_coarse);
  v("samples", seq_);
  v("other_records", other_records_);
}

}  // namespace navd::drv::gps

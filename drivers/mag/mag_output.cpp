#include "drivers/mag/mag_output.h"

#include <algorithm>
#include <cmath>

namespace navd::drv {

MagOutput::MagOutput(const MagDecoderConfig& c)
    : stream_(c.stream),
      latency_ns_(c.latency_ns),
      range_nT_(c.range_nT),
      has_counter_(c.transport != MagTransport::Modbus) {}

bool MagOutput::accept_counter(std::uint16_t sensor_seq) {
  const MagSequence::Step s = seq_.step(sensor_seq);
  if (s == MagSequence::Step::Repeat) return false;
  if (s != MagSequence::Step::Next) stale_ = true;
  return true;
}

std::uint32_t MagOutput::range_flags(const Eigen::Vector3d& B_m_nT) const {
  return B_m_nT.cwiseAbs().maxCoeff() >= range_nT_ ? kSaturated : 0u;
}

void MagOutput::emit(SampleSink& out, const Eigen::Vector3d& B_m_nT, double temp_C, std::int64_t t_ref_ns,
                     std::int64_t t_arrival_ns, std::uint32_t flags) {
  MagReading r;
  r.meta.source = Source::Mag;
  r.meta.stream = stream_;
  r.meta.seq = samples_++;
  r.meta.t_valid_ns = std::min(t_ref_ns - latency_ns_, t_arrival_ns);
  r.meta.t_arrival_ns = t_arrival_ns;
  r.meta.flags = flags | (stale_ ? kStale : 0u);
  r.payload.t_ns = r.meta.t_valid_ns;
  r.payload.B_m_nT = B_m_nT;
  r.payload.has_temperature = !std::isnan(temp_C);
  r.payload.temp_C = r.payload.has_temperature ? temp_C : 0.0;
  stale_ = false;
  if (r.meta.flags & kSaturated) ++saturated_;
  if (r.meta.flags & kStale) ++stale_samples_;
  out.mag(r);
}

void MagOutput::visit_counters(const CounterVisitor& v) const {
  v("samples", samples_);
  v("saturated", saturated_);
  v("stale", stale_samples_);
  if (has_counter_) seq_.visit_counters(v);
}

}  // namespace navd::drv

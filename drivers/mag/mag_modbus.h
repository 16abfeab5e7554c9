// The analog fluxgate behind a Modbus ADC module: one input-register block
// (function 4) of X, Y, Z (and a temperature channel) per poll, read by the
// transport at poll_rate_hz as read_input_registers(first_register, channels).
// Counts to volts to nT per axis (mag_config.h); a channel at a rail of its
// converter flags the sample kSaturated. The time of validity is the reply's
// arrival minus latency_ns.
//
// Such modules carry no sample counter: a poll faster than the module's
// conversion reads the same conversion twice, and nothing in the block tells;
// the samples handed on are one per block read (docs/drivers_mag.md).
#pragma once

#include <cstdint>

#include "drivers/decoder.h"
#include "drivers/mag/mag_config.h"
#include "drivers/mag/mag_output.h"

namespace navd::drv {

class ModbusMagDecoder : public Decoder {
 public:
  /// Throws MagConfigError for an invalid config or one of another transport.
  explicit ModbusMagDecoder(const MagDecoderConfig& c);

  /// A block of another function, unit, address or length is counted
  /// (unexpected_blocks) and dropped; records of other streams or kinds are
  /// counted (ignored_records).
  void feed(const RawRecord& r, SampleSink& out) override;
  void mark_stale(std::int64_t t_ns) override;
  /// blocks, unexpected_blocks, ignored_records, samples, saturated, stale.
  void visit_counters(const CounterVisitor& v) const override;

 private:
  // The field of one block (X, Y, Z first), in nT; `saturated` when an axis
  // channel sits at a rail.
  double volts(std::uint16_t reg) const;
  Eigen::Vector3d field_nT(const std::uint16_t* regs, bool& saturated) const;

  std::uint16_t stream_;
  MagModbusLayout layout_;
  MagOutput output_;
  std::uint64_t blocks_ = 0, unexpected_ = 0, ignored_records_ = 0;
};

}  // namespace navd::drv

// Where the accelerometers' thermal bias (core/thermal_model.h) is removed:
// exactly once, and decided here alone. With the filter's temperature states
// on, the filter models it; otherwise it is taken off the samples before the
// filter: by the IMU decoder for raw streams (with the calibration's model),
// by the feeding loop for samples read from files (with [imu.thermal]).
#pragma once

#include "filter/filter_config.h"

namespace navd {

enum class ThermalStage {
  Filter,   // the filter's temperature states model it
  Samples,  // removed from each sample before the filter
};

inline ThermalStage thermal_stage(const FilterConfig& f) {
  return f.states.accel_temp ? ThermalStage::Filter : ThermalStage::Samples;
}

/// Whether the IMU decoder removes the bias: then its samples reach the
/// feeding loop compensated already (live and from a navlog alike).
inline bool decoder_removes_thermal_bias(const FilterConfig& f) {
  return thermal_stage(f) == ThermalStage::Samples;
}

}  // namespace navd

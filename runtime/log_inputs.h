// A navlog recording (docs/navlog.md) decoded into a run's inputs by the
// config's sensors (SensorSet): `navtool run --log` and `navd --replay`.
#pragma once

#include <string>
#include <vector>

#include "config/config_loader.h"
#include "drivers/imu/calibration.h"
#include "runtime/run_inputs.h"

namespace navd::runtime {

struct LogInputs {
  RunInputs inputs;
  drv::ImuCalibration calibration;    // the one the IMU was decoded with
  std::string calibration_source;     // its file, or "<navlog> (header)"
  std::vector<std::string> warnings;  // for the user: device-ID mismatch, unused streams, damage
  std::string summary;                // records per stream, decoder counters, the file's tail
};

/// The config stored in the recording's header (what was in force when it
/// was recorded), with its calibration_file cleared so that the header's
/// calibration goes with it. Throws ConfigError or NavlogError naming the file.
NavdConfig config_from_log(const std::string& navlog_path);

/// Decodes every record; the calibration is choose_calibration's, with the
/// recording's header as the fallback. Throws NavlogError for an unreadable
/// file, CalibrationFileError for a bad calibration, std::invalid_argument
/// when the calibration does not fit the config; damaged records are skipped
/// and reported, never thrown.
LogInputs read_log_inputs(const NavdConfig& cfg, const std::string& navlog_path);

/// The config the filter runs with on decoded samples: the filter's thermal
/// model is the calibration's (for its temperature states; the decoder
/// removed the bias itself otherwise, config/thermal_rule.h), and its initial
/// sensor-error covariance includes the calibration's uncertainty
/// (runtime/calibration_prior.h). Throws std::invalid_argument for a
/// calibration whose uncertainty is undefined.
NavdConfig config_for_decoded(const NavdConfig& cfg, const drv::ImuCalibration& cal);

}  // namespace navd::runtime
